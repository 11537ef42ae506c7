#include "benchmark/harness/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace zsn::bench {

Progress::Progress(std::string name, size_t total, bool on, std::string unit)
    : name_(std::move(name)), unit_(std::move(unit)), total_(total), on_(on) {
  tty_ = ::isatty(fileno(stderr));
}

bool Progress::Milestone(size_t done) const {
  if (total_ == 0) return false;
  if (done >= total_) return true;
  // The first count at or past each tenth.
  return done * 10 / total_ != (done - 1) * 10 / total_;
}

std::string Progress::Line(size_t done, double seconds) const {
  const double rate = done / std::max(seconds, 1e-9);
  const int width = 30;
  const int filled = total_ ? static_cast<int>(width * std::min(done, total_) / total_) : width;
  char buf[512];
  std::snprintf(buf, sizeof buf, "%s [%.*s%*s] %zu/%zu  %.2f %s/s  ETA %.0f s", name_.c_str(), filled,
                "##############################", width - filled, "", done, total_, rate, unit_.c_str(),
                (total_ > done ? total_ - done : 0) / std::max(rate, 1e-9));
  return buf;
}

void Progress::Tick(size_t done) {
  if (!on_ || total_ == 0) return;
  if (!tty_ && !Milestone(done)) return;
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::string line = Line(done, secs);
  std::fprintf(stderr, "%s%s%s", tty_ ? "\r" : "", line.c_str(), !tty_ || done >= total_ ? "\n" : "");
  std::fflush(stderr);
}

}  // namespace zsn::bench
