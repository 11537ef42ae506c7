// The training log of `zsonbench train ...`: each line stamped with the seconds
// since the start, printed and rewritten atomically to the log file after every
// line, so a crash loses nothing that was printed.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

#include "scenes/layout/file_io.h"

namespace zsn::cli {

class TrainingLog {
 public:
  // `previous`: text the log continues (empty for a new log).
  TrainingLog(std::string path, std::string previous = {})
      : path_(std::move(path)), text_(std::move(previous)), start_(std::chrono::steady_clock::now()) {}
  void operator()(const std::string& line) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    char stamp[32];
    std::snprintf(stamp, sizeof stamp, "[%7.1f s] ", s);
    std::printf("%s%s\n", stamp, line.c_str());
    std::fflush(stdout);
    text_ += stamp + line + "\n";
    scenes::WriteFileAtomic(path_, text_);
  }

 private:
  std::string path_, text_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace zsn::cli
