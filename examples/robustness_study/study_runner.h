#pragma once
// How robustness_study spreads a study's samples: threads in one process, or MPI ranks (when
// built with MPI and started by mpirun), rank 0 owning the database. Either way sample i of a
// cell runs as RunSample(the cell's function, i, SampleSeed(seed, i)) — what RunMonteCarlo does
// — so the stored numbers do not depend on who ran it.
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

/// True when this process was started by mpirun and blocksim was built with MPI.
bool LaunchedByMpi();

#ifdef BLOCKSIM_HAVE_MPI
/// Under mpirun: rank 0 hands out `items` one at a time to whichever rank asks (a rank that
/// finishes early takes more), runs `threads` threads of its own beside, and calls `sink` for
/// every result; the other ranks compute and send theirs. Returns on every rank when all are
/// done. `items` and `sink` are used on rank 0 only.
void RunStudyOnMpi(const Study& study, const std::vector<StudyItem>& items, int threads,
                   const StudyResultSink& sink);
#endif

}  // namespace blocksim
