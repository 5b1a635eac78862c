#pragma once
// tune_gains under mpirun: rank 0 runs the search (and owns the database); each candidate's runs
// are handed out to every rank (common/ranks.h). A run is MakeRun wherever it is made, so a
// tuning's evaluations are the same, bit for bit, on any number of ranks and threads.
#include "diagrams/tuning.h"

namespace blocksim {

/// On rank 0: a candidate's runs on every rank, `threads` threads of rank 0 beside.
CandidateRunner RanksRunner(const TuningFile& tuning, int threads);

/// On every other rank: makes the runs rank 0 hands out, until it releases the ranks.
void ServeTuning(const TuningFile& tuning);

}  // namespace blocksim
