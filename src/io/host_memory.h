// What the host says about memory: how much is available (the job refuses frame buffers that
// would not fit) and this process's peak resident set (`--stats` "peak_rss_bytes").
#pragma once

#include <cstddef>

namespace ryan {

// MemAvailable of /proc/meminfo in bytes, or 0 where it is unknown.
std::size_t availableMemoryBytes();

// The process's peak resident set size so far, in bytes (getrusage).
std::size_t peakRssBytes();

}  // namespace ryan
