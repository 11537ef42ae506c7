// A progress report on stderr for long commands (suites, evaluations): on a
// terminal one line redrawn in place with a bar, the rate and the time left;
// elsewhere (a log file, CI) a line at every tenth of the work and at the end,
// not hundreds of carriage returns.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace zsn::bench {

class Progress {
 public:
  // `unit`: what is counted ("episodes", "cases"); `on` false prints nothing.
  Progress(std::string name, size_t total, bool on = true, std::string unit = "episodes");
  void Tick(size_t done);
  // The line for `done` of the total after `seconds` (no carriage return or newline).
  std::string Line(size_t done, double seconds) const;
  // Whether a non-terminal prints at `done`: every tenth of the total, and the last.
  bool Milestone(size_t done) const;

 private:
  std::string name_, unit_;
  size_t total_;
  bool on_, tty_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace zsn::bench
