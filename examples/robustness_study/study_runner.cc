#include "examples/robustness_study/study_runner.h"

#include <cstdlib>
#include <set>

namespace blocksim {

SampleFunction CellFunction(const Study& study, const StudyCell& cell) {
  return [&study, cell](std::int64_t, std::uint64_t seed) {
    return RunStudySample(study, cell, seed);
  };
}

void RunStudyOnThreads(const Study& study, const std::vector<StudyItem>& items, int threads,
                       const StudyResultSink& sink) {
  const std::vector<StudyCell> cells = study.Cells();
  for (int c = 0; c < static_cast<int>(cells.size()); ++c) {
    std::set<std::int64_t> wanted;
    for (const StudyItem& item : items)
      if (item.cell == c) wanted.insert(item.sample_index);
    if (wanted.empty()) continue;
    MonteCarloOptions options;
    options.base_seed = study.seed;
    options.num_threads = threads;
    options.skip = [&](std::int64_t i) { return !wanted.count(i); };
    options.on_result = [&](const MonteCarloResult& r) { sink(c, r); };
    RunMonteCarlo(*wanted.rbegin() + 1, CellFunction(study, cells[c]), options);
  }
}

bool LaunchedByMpi() {
#ifdef BLOCKSIM_HAVE_MPI
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") ||
         std::getenv("PMIX_RANK");
#else
  return false;
#endif
}

}  // namespace blocksim
