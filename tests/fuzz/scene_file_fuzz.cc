// Scene sidecars (.scene.json): the fuzzed text is the sidecar of a real
// house mesh (a small generated house exported once, at start), loaded as
// LoadScene does (layout, nodes against the mesh's nodes, counts).
#include <unistd.h>

#include <filesystem>

#include "scenes/layout/file_io.h"
#include "scenes/mesh/house_mesh.h"
#include "scenes/mesh/scene_file.h"
#include "scenes/procgen/house_generator.h"
#include "tests/fuzz/fuzz_target.h"

namespace {

// The temporary folder, removed when the fuzzer exits.
struct TempFolder {
  std::filesystem::path path;
  ~TempFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

std::filesystem::path Folder() {
  static const TempFolder dir{[] {
    const auto d = std::filesystem::temp_directory_path() / ("zsn_fuzz_scene_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    const zsn::scenes::Layout l = zsn::scenes::GenerateHouse(6);
    const std::string sidecar = zsn::scenes::ExportScene((d / "house").string(), l, zsn::scenes::BuildHouseMesh(l));
    // ZSN_FUZZ_SEED_OUT: where to copy this sidecar (the seed corpus's start).
    if (const char* out = std::getenv("ZSN_FUZZ_SEED_OUT")) {
      std::filesystem::copy_file(sidecar, std::filesystem::path(out) / "house.scene.json",
                                 std::filesystem::copy_options::overwrite_existing);
    }
    return d;
  }()};
  return dir.path;
}

}  // namespace

ZSN_FUZZ_TARGET(bytes) {
  const std::string path = (Folder() / "fuzz.scene.json").string();
  zsn::scenes::WriteFileAtomic(path, bytes);
  zsn::scenes::LoadScene(path);
}
