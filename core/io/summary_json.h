// summary.json (and any other JSON result file), written atomically: readers and a crash see
// the previous file or the complete new one. The lead assembles the content.
#pragma once
#include <string>

#include "scene/fields.h"  // bedlab::Json

namespace bedlab {

// Pretty-printed (2-space indent) JSON followed by a newline. Throws InputError naming the path.
void write_json_atomic(const std::string& path, const Json& j);

}  // namespace bedlab
