#include "examples/tune_gains/tuning_ranks.h"

#include "examples/common/ranks.h"

namespace blocksim {

namespace {

std::string CandidateBytes(const CandidateRuns& candidate) {
  ByteWriter out;
  out.Put(static_cast<int>(candidate.variant));
  out.PutVector(candidate.values);
  out.Put<std::uint64_t>(candidate.scenarios.size());
  for (const std::string& s : candidate.scenarios) out.PutString(s);
  out.Put(candidate.samples);
  out.Put(candidate.base_seed);
  return out.bytes();
}

CandidateRuns CandidateOf(const std::string& bytes) {
  ByteReader in(bytes);
  CandidateRuns candidate;
  candidate.variant = static_cast<Variant>(in.Get<int>());
  candidate.values = in.GetVector<double>();
  const auto scenarios = in.Get<std::uint64_t>();
  for (std::uint64_t i = 0; i < scenarios; ++i) candidate.scenarios.push_back(in.GetString());
  candidate.samples = in.Get<std::int64_t>();
  candidate.base_seed = in.Get<std::uint64_t>();
  return candidate;
}

// Run k of the candidate: its results as bytes (the scenario, sample and seed are k's).
ItemFunction RunsOf(const TuningFile& tuning, const CandidateRuns& candidate) {
  return [&tuning, candidate, pending = candidate.Pending()](std::int64_t k) {
    TuningRun run = pending.at(static_cast<std::size_t>(k));
    MakeRun(tuning, candidate, run);
    ByteWriter out;
    out.PutVector(std::vector<double>(run.rms_rad.data(), run.rms_rad.data() + run.rms_rad.size()));
    out.Put(run.max_abs_error_rad);
    out.Put<std::uint8_t>(run.diverged);
    out.Put(run.stop_time_s);
    out.PutString(run.reason);
    out.Put(run.wall_s);
    return out.bytes();
  };
}

void ReadResults(const std::string& bytes, TuningRun& run) {
  ByteReader in(bytes);
  const std::vector<double> rms = in.GetVector<double>();
  run.rms_rad = Eigen::Map<const Vector>(rms.data(), static_cast<Eigen::Index>(rms.size()));
  run.max_abs_error_rad = in.Get<double>();
  run.diverged = in.Get<std::uint8_t>() != 0;
  run.stop_time_s = in.Get<double>();
  run.reason = in.GetString();
  run.wall_s = in.Get<double>();
}

}  // namespace

CandidateRunner RanksRunner(const TuningFile& tuning, int threads) {
  return [&tuning, threads](const CandidateRuns& candidate,
                            const std::function<bool(const TuningRun&)>& skip,
                            const std::function<void(const TuningRun&)>& on_run) {
    std::vector<TuningRun> runs = candidate.Pending();
    std::vector<std::int64_t> items;
    for (std::size_t k = 0; k < runs.size(); ++k)
      if (!skip || !skip(runs[k])) items.push_back(static_cast<std::int64_t>(k));
    RunJobOnRanks(CandidateBytes(candidate), items, threads, RunsOf(tuning, candidate),
                  [&](std::int64_t k, const std::string& result) {
                    ReadResults(result, runs[k]);
                    if (on_run) on_run(runs[k]);
                  });
    std::vector<TuningRun> ran;
    for (const std::int64_t k : items) ran.push_back(runs[k]);
    return ran;
  };
}

void ServeTuning(const TuningFile& tuning) {
  ServeRankZero([&](const std::string& job) { return RunsOf(tuning, CandidateOf(job)); });
}

}  // namespace blocksim
