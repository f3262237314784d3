#include "io/summary_json.h"

#include "io/atomic_file.h"

namespace bedlab {

void write_json_atomic(const std::string& path, const Json& j) {
  // Non-finite numbers have no JSON form; nlohmann writes them as null (documented there).
  io::write_text_atomic(path, j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n");
}

}  // namespace bedlab
