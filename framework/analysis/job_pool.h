#pragma once
// A job pool: independent jobs 0 … count−1 on a few threads, for programs and the Monte Carlo
// runner (monte_carlo.h). Jobs start in index order, so a caller that puts its longest jobs
// first has its threads finish together.
#include <cstddef>
#include <functional>

namespace blocksim {

/// The threads RunJobs uses: `requested` (0: one per core), at least 1, at most `count` (when
/// count > 0).
int JobThreads(int requested, std::size_t count);

/// Runs job(k) once for every k in [0, count) on JobThreads(threads, count) threads, the calling
/// thread among them. If a job throws, no further job starts, those running finish, and the
/// first exception is rethrown here.
void RunJobs(std::size_t count, int threads, const std::function<void(std::size_t)>& job);

}  // namespace blocksim
