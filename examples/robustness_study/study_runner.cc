#include "examples/robustness_study/study_runner.h"

#include <set>

#include "examples/common/ranks.h"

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

namespace {

// An item on the wire: sample_index × cells + cell.
ItemFunction SampleOfItem(const Study& study, const std::vector<StudyCell>& cells) {
  return [&study, &cells](std::int64_t item) {
    const auto num_cells = static_cast<std::int64_t>(cells.size());
    const std::int64_t sample = item / num_cells;
    const MonteCarloResult r = RunSample(CellFunction(study, cells[item % num_cells]), sample,
                                         SampleSeed(study.seed, sample));
    ByteWriter out;
    out.Put(r.index);
    out.Put(r.seed);
    out.Put(r.wall_s);
    out.PutVector(r.output.values);
    out.PutString(r.output.note);
    out.PutString(r.error);
    return out.bytes();
  };
}

MonteCarloResult ResultOf(const std::string& bytes) {
  ByteReader in(bytes);
  MonteCarloResult r;
  r.index = in.Get<std::int64_t>();
  r.seed = in.Get<std::uint64_t>();
  r.wall_s = in.Get<double>();
  r.output.values = in.GetVector<double>();
  r.output.note = in.GetString();
  r.error = in.GetString();
  return r;
}

}  // namespace

void RunStudyOnRanks(const Study& study, const std::vector<StudyItem>& items, int threads,
                     const StudyResultSink& sink) {
  const std::vector<StudyCell> cells = study.Cells();
  const auto num_cells = static_cast<std::int64_t>(cells.size());
  std::vector<std::int64_t> wire;
  for (const StudyItem& item : items) wire.push_back(item.sample_index * num_cells + item.cell);
  RunJobOnRanks("", wire, threads, SampleOfItem(study, cells),
                [&](std::int64_t item, const std::string& result) {
                  sink(static_cast<int>(item % num_cells), ResultOf(result));
                });
  ReleaseRanks();
}

void ServeStudy(const Study& study) {
  const std::vector<StudyCell> cells = study.Cells();
  ServeRankZero([&](const std::string&) { return SampleOfItem(study, cells); });
}

}  // namespace blocksim
