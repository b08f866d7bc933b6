// Warnings and progress messages. The library never prints directly; it calls these, and the
// CLI decides where they go (stderr, or nowhere with --quiet).
#pragma once

#include <functional>
#include <mutex>
#include <string>

namespace ryan {

enum class LogLevel { Info, Warning };

using LogSink = std::function<void(LogLevel, const std::string&)>;

namespace detail {
inline LogSink& logSink() {
  static LogSink sink;
  return sink;
}
inline std::mutex& logMutex() {
  static std::mutex m;
  return m;
}
}  // namespace detail

// Installs the sink (nullptr: drop everything). Not thread-safe against concurrent logging.
inline void setLogSink(LogSink sink) { detail::logSink() = std::move(sink); }

inline void log(LogLevel level, const std::string& message) {
  std::lock_guard lock(detail::logMutex());
  if (detail::logSink()) detail::logSink()(level, message);
}
inline void warn(const std::string& message) { log(LogLevel::Warning, message); }
inline void info(const std::string& message) { log(LogLevel::Info, message); }

}  // namespace ryan
