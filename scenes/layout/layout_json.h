// The layout's JSON form (docs/scene-format.md). Reading is strict: an unknown or
// missing key, a wrong type or an unknown room type is a FormatError naming the
// file and the JSON path ("rooms[3].polygon[2]") and what was expected.
// Writing then reading gives back the same layout exactly (doubles round-trip).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "scenes/layout/layout.h"

namespace zsn::scenes {

inline constexpr const char* kLayoutFormat = "zsonbench-layout";
inline constexpr int kLayoutVersion = 1;

nlohmann::json LayoutToJson(const Layout& layout);
// `where` names the source (a path) in error messages.
Layout LayoutFromJson(const nlohmann::json& json, const std::string& where);

std::string LayoutToString(const Layout& layout);  // pretty JSON with a newline
Layout ReadLayoutFile(const std::string& path);
// The same from a file's text (`where` names it in errors).
Layout ParseLayout(const std::string& text, const std::string& where);
void WriteLayoutFile(const std::string& path, const Layout& layout);

}  // namespace zsn::scenes
