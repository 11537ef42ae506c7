#include "core/file_io.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>

#include "core/error.h"

namespace zsn::api {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path + ": cannot open for reading: " + std::strerror(errno));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

void CheckInsidePath(const std::string& path, const std::string& where) {
  namespace fs = std::filesystem;
  if (path.empty()) throw FormatError(where + ": empty");
  for (const char c : path) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) throw FormatError(where + ": a control character in the name");
  }
  const fs::path p(path);
  if (p.is_absolute() || path[0] == '~') {
    throw FormatError(where + ": '" + path + "' is absolute; expected a name inside its folder");
  }
  for (const fs::path& part : p) {
    if (part == "..") throw FormatError(where + ": '" + path + "' leaves its folder (..)");
  }
}

void WriteFileAtomic(const std::string& path, const std::string& contents) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  if (target.has_parent_path()) fs::create_directories(target.parent_path());
  // A temporary name of its own per process, thread and call: two threads
  // writing the same file never write into one temporary.
  static std::atomic<unsigned long> calls{0};
  const std::string tmp = path + ".tmp." + std::to_string(::getpid()) + "." +
                          std::to_string(std::hash<std::thread::id>{}(std::this_thread::get_id()) % 1000000007UL) + "." +
                          std::to_string(calls.fetch_add(1));
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw IoError(tmp + ": cannot open for writing: " + std::strerror(errno));
  size_t written = 0;
  while (written < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = std::strerror(n < 0 ? errno : EIO);
      ::close(fd);
      std::remove(tmp.c_str());
      throw IoError(tmp + ": write failed: " + why);
    }
    written += static_cast<size_t>(n);
  }
  // The bytes on disk before the name points at them, and the new name on
  // disk too: after a crash the file is the old one or the new one, whole.
  if (::fsync(fd) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    std::remove(tmp.c_str());
    throw IoError(tmp + ": fsync failed: " + why);
  }
  ::close(fd);
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw IoError(path + ": cannot rename into place: " + ec.message());
  }
  const std::string dir = target.has_parent_path() ? target.parent_path().string() : std::string(".");
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);  // best effort: some file systems do not sync directories
    ::close(dfd);
  }
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

}  // namespace zsn::api
