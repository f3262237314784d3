// libFuzzer target: bytes -> JSON text -> bedlab::parse_scene (+ the gas sections' own parsers
// and the inlet schedule the engine evaluates right after parsing).
//
// Expected outcomes for any input: the text is not JSON (nlohmann discarded value), or the
// scene is refused with bedlab::InputError, or it parses. Anything else -- another exception
// type, a crash, a hang, an out-of-memory, an ASan/UBSan report -- is a bug (the fuzzer
// aborts and writes the input as crash-*/timeout-*/oom-*).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cfd/cfd_params.h"
#include "common/errors.h"
#include "dem/time_step.h"
#include "lbm/lbm_params.h"
#include "scene/scene.h"

namespace {

[[noreturn]] void report(const char* what, const char* msg) {
  std::fprintf(stderr, "fuzz_scene: unexpected %s: %s\n", what, msg);
  std::abort();  // libFuzzer records the input
}

void exercise(const bedlab::Json& j) {
  bedlab::Scene s;
  try {
    s = bedlab::parse_scene(j);
  } catch (const bedlab::InputError& e) {
    if (e.field().empty()) report("InputError without a field", e.what());
    return;
  }
  // What the engine derives from an accepted scene before it builds anything.
  volatile double sink = bedlab::dem::time_step_s(s) + s.gas.inlet.at(0) + s.gas.inlet.at(s.run.duration_s) +
                         s.gas.inlet.end_time_s() + double(s.gas.inlet.plateaus(s.run.duration_s).size());
  (void)sink;
  // The gas sections are parsed by their modules when the effects are built.
  try {
    (void)bedlab::cfd::parse_cfd_params(s);
  } catch (const bedlab::InputError&) {
  }
  try {
    (void)bedlab::lbm::parse_lbm_params(s.gas.lbm, s.gas.inlet.velocity_m_per_s);
  } catch (const bedlab::InputError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Same options as load_scene_file: comments allowed. No exceptions from the JSON parser.
  bedlab::Json j = bedlab::Json::parse(data, data + size, nullptr, /*allow_exceptions=*/false,
                                       /*ignore_comments=*/true);
  if (j.is_discarded()) return 0;
  try {
    exercise(j);
  } catch (const bedlab::InputError& e) {
    (void)e;  // a gas parser's refusal escaping is still a refusal
  } catch (const std::exception& e) {
    report("exception", e.what());
  } catch (...) {
    report("exception", "(not a std::exception)");
  }
  return 0;
}
