#include "rcrs_protocol/logging.h"

#include <spdlog/sinks/null_sink.h>

namespace rcrs {

std::shared_ptr<spdlog::logger> null_logger() {
  static const std::shared_ptr<spdlog::logger> logger = [] {
    auto l = std::make_shared<spdlog::logger>("rcrs-null", std::make_shared<spdlog::sinks::null_sink_mt>());
    l->set_level(spdlog::level::off);
    return l;
  }();
  return logger;
}

}  // namespace rcrs
