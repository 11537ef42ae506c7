// Errors and invariant checks shared by every part of zsonbench.
//
// Bad input (a scene file, a suite file, an LLM reply) is expected: loaders throw
// a zsn::Error whose message names the file, the line or key and what was wanted.
// A broken invariant is a bug: ZSN_CHECK aborts with the condition's text.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace zsn {

// Base of every exception zsonbench throws for bad input.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

// Input that does not parse or does not follow its format.
class FormatError : public Error {
 public:
  using Error::Error;
};

// A file or directory that is missing or cannot be read or written.
class IoError : public Error {
 public:
  using Error::Error;
};

namespace internal {
[[noreturn]] inline void CheckFailed(const char* condition, const char* file, int line,
                                     const std::string& message) {
  std::fprintf(stderr, "ZSN_CHECK failed at %s:%d: %s%s%s\n", file, line, condition,
               message.empty() ? "" : ": ", message.c_str());
  std::abort();
}
}  // namespace internal

}  // namespace zsn

// Always on, in every build type.
#define ZSN_CHECK(condition)                                              \
  do {                                                                    \
    if (!(condition)) ::zsn::internal::CheckFailed(#condition, __FILE__, __LINE__, ""); \
  } while (0)

#define ZSN_CHECK_MSG(condition, message)                                            \
  do {                                                                               \
    if (!(condition)) ::zsn::internal::CheckFailed(#condition, __FILE__, __LINE__, (message)); \
  } while (0)
