// The one logging facade of the project. A default-constructed Logger is silent, so library
// code that takes a Logger stays quiet in tests; main() builds a stderr logger and passes it down.
#pragma once

#include <fmt/format.h>

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <utility>

namespace duloc {

enum class LogLevel { kDebug = 0, kInfo = 1, kWarn = 2, kError = 3 };

/// Where log lines go: level, component (e.g. "duloc-sim" or "IGV07"), message.
using LogSink = std::function<void(LogLevel, std::string_view component, std::string_view message)>;

/// Parses "debug", "info", "warn", "error"; throws std::invalid_argument naming the bad text.
LogLevel parseLogLevel(std::string_view text);

/// A sink writing "2026-12-13T09:40:00.123Z I component: message" lines to stderr (thread-safe).
LogSink makeStderrSink();

class Logger {
 public:
  Logger() = default;
  Logger(LogSink sink, std::string component, LogLevel min_level = LogLevel::kInfo)
      : sink_(std::make_shared<LogSink>(std::move(sink))),
        component_(std::move(component)),
        min_level_(min_level) {}

  /// Same sink and level, another component name (e.g. a vehicle id).
  Logger child(std::string component) const {
    Logger copy = *this;
    copy.component_ = std::move(component);
    return copy;
  }

  bool enabled(LogLevel level) const { return sink_ && level >= min_level_; }

  template <typename... Args>
  void log(LogLevel level, fmt::format_string<Args...> format, Args&&... args) const {
    if (!enabled(level)) return;
    (*sink_)(level, component_, fmt::format(format, std::forward<Args>(args)...));
  }
  template <typename... Args>
  void debug(fmt::format_string<Args...> format, Args&&... args) const {
    log(LogLevel::kDebug, format, std::forward<Args>(args)...);
  }
  template <typename... Args>
  void info(fmt::format_string<Args...> format, Args&&... args) const {
    log(LogLevel::kInfo, format, std::forward<Args>(args)...);
  }
  template <typename... Args>
  void warn(fmt::format_string<Args...> format, Args&&... args) const {
    log(LogLevel::kWarn, format, std::forward<Args>(args)...);
  }
  template <typename... Args>
  void error(fmt::format_string<Args...> format, Args&&... args) const {
    log(LogLevel::kError, format, std::forward<Args>(args)...);
  }

 private:
  std::shared_ptr<LogSink> sink_;
  std::string component_;
  LogLevel min_level_ = LogLevel::kInfo;
};

}  // namespace duloc
