// One spdlog logger per part ("scenes", "sim", ...), writing to stderr, with the
// level taken from the ZSN_LOG environment variable (trace, debug, info, warn,
// error, off; default info). Libraries log through this, never std::cout.
#pragma once

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cstdlib>
#include <memory>
#include <string>

namespace zsn {

inline std::shared_ptr<spdlog::logger> Log(const std::string& part) {
  if (auto existing = spdlog::get(part)) return existing;
  auto logger = spdlog::stderr_color_mt(part);
  const char* level = std::getenv("ZSN_LOG");
  logger->set_level(level ? spdlog::level::from_str(level) : spdlog::level::info);
  logger->set_pattern("[%H:%M:%S.%e] [%n] %^%l%$ %v");
  return logger;
}

}  // namespace zsn
