#pragma once
// Logger interface: components get a Logger& through their constructor (no global logger).

#include <fmt/core.h>

#include <cstdio>
#include <mutex>
#include <string>
#include <string_view>

namespace unison {

enum class LogLevel : int { Debug = 0, Info = 1, Warn = 2, Error = 3, Off = 4 };

class Logger {
 public:
  virtual ~Logger() = default;
  /// `topic` names the component ("net", "wm", "referee"), so output can be filtered at run time.
  virtual void write(LogLevel level, std::string_view topic, std::string_view text) = 0;
  [[nodiscard]] virtual bool enabled(LogLevel level) const = 0;

  template <typename... Args>
  void log(LogLevel level, std::string_view topic, fmt::format_string<Args...> f, Args&&... args) {
    if (enabled(level)) write(level, topic, fmt::format(f, std::forward<Args>(args)...));
  }
  template <typename... Args>
  void info(std::string_view topic, fmt::format_string<Args...> f, Args&&... args) {
    log(LogLevel::Info, topic, f, std::forward<Args>(args)...);
  }
  template <typename... Args>
  void warn(std::string_view topic, fmt::format_string<Args...> f, Args&&... args) {
    log(LogLevel::Warn, topic, f, std::forward<Args>(args)...);
  }
  template <typename... Args>
  void error(std::string_view topic, fmt::format_string<Args...> f, Args&&... args) {
    log(LogLevel::Error, topic, f, std::forward<Args>(args)...);
  }
  template <typename... Args>
  void debug(std::string_view topic, fmt::format_string<Args...> f, Args&&... args) {
    log(LogLevel::Debug, topic, f, std::forward<Args>(args)...);
  }
};

/// Writes "[level] topic: text" lines to a FILE* (stderr by default); thread-safe.
class StreamLogger final : public Logger {
 public:
  explicit StreamLogger(LogLevel min_level = LogLevel::Info, std::FILE* out = stderr, std::string prefix = {})
      : min_level_(min_level), out_(out), prefix_(std::move(prefix)) {}
  void write(LogLevel level, std::string_view topic, std::string_view text) override;
  [[nodiscard]] bool enabled(LogLevel level) const override { return level >= min_level_; }

 private:
  LogLevel min_level_;
  std::FILE* out_;
  std::string prefix_;
  std::mutex mutex_;
};

/// Discards everything (tests, benchmarks).
class NullLogger final : public Logger {
 public:
  void write(LogLevel, std::string_view, std::string_view) override {}
  [[nodiscard]] bool enabled(LogLevel) const override { return false; }
};

}  // namespace unison
