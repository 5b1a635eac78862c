#pragma once
// "[ 120/3000] 8.1 samples/s, 5 min 55 s left" on stderr, at most every 2 s and at the end.
#include <chrono>
#include <cstdint>

namespace blocksim {

class Progress {
 public:
  /// `total` items, `done` of them finished before this run started.
  Progress(std::int64_t total, std::int64_t done) : total_(total), done_(done), start_done_(done) {}
  /// One more item finished (call from one thread at a time).
  void Count();

 private:
  std::int64_t total_, done_, start_done_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_ = start_;
};

}  // namespace blocksim
