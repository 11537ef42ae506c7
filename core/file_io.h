// Whole-file reads and crash-safe writes: a write goes to a temporary file in the
// same folder (a name of its own per process, thread and call), is fsynced and
// renamed over the target, and the folder is fsynced, so a reader never sees
// half a file and a crash leaves the old file or the new one, whole.
// In the leaf module because the house library, the simulator and the harness
// all read and write files.
#pragma once

#include <string>

namespace zsn::api {

std::string ReadFile(const std::string& path);  // throws IoError naming the path
void WriteFileAtomic(const std::string& path, const std::string& contents);

// A path a data file names (a scene's mesh, an episode's scene, a suite's
// name): relative, inside the folder it is read from. Absolute paths, `..`
// parts, empty names and control characters are FormatErrors naming `where`.
void CheckInsidePath(const std::string& path, const std::string& where);

// One CSV field: quoted (with doubled quotes) when it holds a comma, quote or newline.
std::string CsvField(const std::string& field);

}  // namespace zsn::api
