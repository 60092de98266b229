// Stderr sink and level parsing for the logging facade.
#include "duloc/common/logger.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <mutex>
#include <stdexcept>

namespace duloc {

LogLevel parseLogLevel(std::string_view text) {
  if (text == "debug") return LogLevel::kDebug;
  if (text == "info") return LogLevel::kInfo;
  if (text == "warn") return LogLevel::kWarn;
  if (text == "error") return LogLevel::kError;
  throw std::invalid_argument("unknown log level '" + std::string(text) +
                              "' (expected debug, info, warn or error)");
}

LogSink makeStderrSink() {
  auto mutex = std::make_shared<std::mutex>();
  return [mutex](LogLevel level, std::string_view component, std::string_view message) {
    static constexpr char kLetters[] = {'D', 'I', 'W', 'E'};
    const auto now = std::chrono::system_clock::now();
    const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
    const auto millis =
        std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() %
        1000;
    std::tm utc{};
    gmtime_r(&seconds, &utc);
    char stamp[32];
    std::strftime(stamp, sizeof(stamp), "%Y-%m-%dT%H:%M:%S", &utc);
    const std::lock_guard<std::mutex> lock(*mutex);
    std::fprintf(stderr, "%s.%03dZ %c %.*s: %.*s\n", stamp, static_cast<int>(millis),
                 kLetters[static_cast<int>(level)], static_cast<int>(component.size()),
                 component.data(), static_cast<int>(message.size()), message.data());
  };
}

}  // namespace duloc
