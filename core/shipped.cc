#include "core/shipped.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

#ifndef ZSN_SOURCE_DIR
#define ZSN_SOURCE_DIR "."
#endif

namespace zsn::api {
namespace fs = std::filesystem;

std::vector<std::string> ShippedRoots() {
  std::vector<std::string> roots = {"."};
  if (const char* home = std::getenv("ZSN_HOME"); home && *home) roots.push_back(home);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) roots.push_back((exe.parent_path().parent_path() / "share" / "zsonbench").string());
  // ZSN_IGNORE_SOURCE_TREE=1: not the source tree (to check an installed copy stands alone).
  if (const char* ignore = std::getenv("ZSN_IGNORE_SOURCE_TREE"); !ignore || std::string(ignore) != "1") {
    roots.push_back(ZSN_SOURCE_DIR);
  }
  return roots;
}

std::string ShippedPath(const std::string& path) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  std::error_code ec;
  for (const std::string& root : ShippedRoots()) {
    const fs::path p = root == "." ? fs::path(path) : fs::path(root) / path;
    if (fs::exists(p, ec)) return p.string();
  }
  return path;
}

}  // namespace zsn::api
