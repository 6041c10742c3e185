#pragma once
/// @file The injected-logger convention: libraries take a `std::shared_ptr<spdlog::logger>` and default to a
/// silent one.

#include <spdlog/logger.h>

#include <memory>

namespace rcrs {

/// A shared logger that drops everything (a null sink); never nullptr.
std::shared_ptr<spdlog::logger> null_logger();
/// `logger` itself, or null_logger() when it is nullptr.
inline std::shared_ptr<spdlog::logger> or_null_logger(std::shared_ptr<spdlog::logger> logger) {
  return logger ? std::move(logger) : null_logger();
}

}  // namespace rcrs
