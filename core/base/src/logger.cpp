#include "unison/base/logger.hpp"

namespace unison {

namespace {
const char* level_name(LogLevel level) {
  switch (level) {
    case LogLevel::Debug: return "debug";
    case LogLevel::Info: return "info";
    case LogLevel::Warn: return "warn";
    case LogLevel::Error: return "error";
    case LogLevel::Off: break;
  }
  return "off";
}
}  // namespace

void StreamLogger::write(LogLevel level, std::string_view topic, std::string_view text) {
  if (!enabled(level)) return;
  std::lock_guard lock(mutex_);
  fmt::print(out_, "{}[{}] {}: {}\n", prefix_, level_name(level), topic, text);
  std::fflush(out_);
}

}  // namespace unison
