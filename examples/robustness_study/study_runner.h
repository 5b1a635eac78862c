#pragma once
// How robustness_study spreads a study's samples: threads in one process, or MPI ranks (ranks.h),
// rank 0 owning the database. Either way sample i of a cell runs as RunSample(the cell's
// function, i, SampleSeed(seed, i)) — what RunMonteCarlo does — so the stored numbers do not
// depend on who ran it.
#include <cstdint>
#include <functional>
#include <vector>

#include "diagrams/study.h"

namespace blocksim {

struct StudyItem {
  int cell = 0;  // index into Study::Cells()
  std::int64_t sample_index = 0;
};

/// Called for every finished sample, one call at a time, on the process that owns the database.
using StudyResultSink = std::function<void(int cell, const MonteCarloResult&)>;

/// The function of sample i of cell `cell`: RunStudySample on that cell.
SampleFunction CellFunction(const Study& study, const StudyCell& cell);

/// Runs `items` on `threads` threads of this process (RunMonteCarlo per cell).
void RunStudyOnThreads(const Study& study, const std::vector<StudyItem>& items, int threads,
                       const StudyResultSink& sink);

/// Under mpirun, on rank 0: hands out `items` to every rank (RunJobOnRanks, `threads` of its
/// own beside) and calls `sink` for every result, then releases the other ranks.
void RunStudyOnRanks(const Study& study, const std::vector<StudyItem>& items, int threads,
                     const StudyResultSink& sink);
/// Under mpirun, on every other rank: computes the samples rank 0 hands out, until released.
void ServeStudy(const Study& study);

}  // namespace blocksim
