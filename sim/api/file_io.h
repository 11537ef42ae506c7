// Whole-file reads and crash-safe writes: a write goes to a temporary file in the
// same folder and is renamed over the target, so a reader never sees half a file.
// In the leaf module because the house library, the simulator and the harness
// all read and write files.
#pragma once

#include <string>

namespace zsn::api {

std::string ReadFile(const std::string& path);  // throws IoError naming the path
void WriteFileAtomic(const std::string& path, const std::string& contents);

// One CSV field: quoted (with doubled quotes) when it holds a comma, quote or newline.
std::string CsvField(const std::string& field);

}  // namespace zsn::api
