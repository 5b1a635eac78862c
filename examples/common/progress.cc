#include "examples/common/progress.h"

#include <cstdio>

namespace blocksim {

void Progress::Count() {
  ++done_;
  const auto now = std::chrono::steady_clock::now();
  if (done_ < total_ && now - last_ < std::chrono::seconds(2)) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done_ - start_done_) / elapsed : 0;
  const double left = rate > 0 ? static_cast<double>(total_ - done_) / rate : 0;
  std::fprintf(stderr, "[%5lld/%lld] %.1f samples/s, %d min %02d s left\n",
               static_cast<long long>(done_), static_cast<long long>(total_), rate,
               static_cast<int>(left) / 60, static_cast<int>(left) % 60);
}

}  // namespace blocksim
