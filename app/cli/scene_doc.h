// The scene file reference (docs/scene.md), generated from the field declarations: every Fields
// getter with its doc string, range and default, in core/scene and the gas modules' parsers.
#pragma once
#include <string>

namespace bedlab::cli {

// The whole Markdown page. Throws std::logic_error naming any declared field without a doc string.
std::string scene_reference_markdown();

}  // namespace bedlab::cli
