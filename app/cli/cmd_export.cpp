// bedlab-cli export RUN --out FILE.h5: a compact recording of a saved run (core/io/recording.h).
#include <cstdio>

#include "args.h"
#include "commands.h"
#include "common/errors.h"
#include "io/recording.h"
#include "io/run_paths.h"

namespace bedlab::cli {

namespace {
const char* kHelp =
    "usage: bedlab-cli export RUN_DIR|FILE.h5 --out FILE.h5 [--every S] [--from S] [--to S]\n"
    "          [--slice-stride K] [--keep-field]\n"
    "Writes a compact recording of a saved run for replay and sharing: the particles and the gas\n"
    "slice (as means over K x K blocks) as float32, shuffled and deflated, in the snapshot format\n"
    "that bedlab --open / --compare, bedlab-cli render / movie and ParaView (FILE.xmf) read. The\n"
    "3-D gas field is dropped unless --keep-field. --every S keeps snapshots at least S apart.\n";
}

int cmd_export(const ArgList& argv) {
  Args a(argv, {"--out", "--every", "--from", "--to", "--slice-stride"}, {"--help", "--keep-field"});
  if (a.has("--help")) { std::fputs(kHelp, stdout); return kExitOk; }
  if (a.positional().size() != 1) throw InputError("export", std::string("expects one RUN_DIR or FILE.h5\n") + kHelp);
  if (!a.value("--out")) throw InputError("--out", std::string("is required (the recording's FILE.h5)\n") + kHelp);
  const std::string source = run_snapshots_file(a.positional()[0]);
  RecordingOptions o;
  o.every_s = a.number("--every", 0, 0, 1e6);
  o.from_s = a.number("--from", 0, 0, 1e6);
  o.to_s = a.number("--to", 1e6, 0, 1e6);
  o.slice_stride = static_cast<int>(a.integer("--slice-stride", 1, 1, 64));
  o.keep_field = a.has("--keep-field");
  const RecordingResult r = write_recording(source, *a.value("--out"), o);
  std::printf("export: %zu snapshots, %.2f MB (source %.1f MB) -> %s\n", r.snapshots, r.bytes / 1e6,
              r.source_bytes / 1e6, a.value("--out")->c_str());
  return kExitOk;
}

}  // namespace bedlab::cli
