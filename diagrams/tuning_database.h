#pragma once
// A tuning's evaluations in SQLite (sqlite_file.h): the table `tuning` holds its settings
// (TuningFile::Identity), `evaluations` one row per evaluated candidate of a variant — its index,
// stage, the parameters' values, objective, constraint, feasibility, note, wall time — and
// `runs` that candidate's runs (scenario, sample, seed, RMS per joint, largest |e|, diverged,
// stop time, reason) and `loops` its loop analyses (with loop bounds), stored together in one
// transaction: a tuning killed at any moment keeps every evaluation it finished, and run again
// replays them (TuneVariant) without running them.
// `validation` holds --validate's runs of a variant's best candidate, each as it finishes.
// A database of a tuning with other settings is refused naming what differs; one TuningDatabase
// at a time holds a file.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "diagrams/sqlite_file.h"
#include "diagrams/tuning.h"

namespace blocksim {

struct StoredEvaluation {
  TuneRecord record;
  std::vector<TuningRun> runs;
  std::vector<TuningLoop> loops;  // with the tuning's loop bounds only
  double wall_s = 0;
};

class TuningDatabase {
 public:
  /// Opens or creates `path` for `tuning`; throws std::runtime_error as StudyDatabase does.
  TuningDatabase(const std::string& path, const TuningFile& tuning);

  /// A variant's stored evaluations, by index.
  std::map<int, StoredEvaluation> Evaluations(Variant variant) const;
  void Insert(Variant variant, const StoredEvaluation& evaluation);

  /// A variant's stored validation runs, by (scenario, sample index).
  std::map<std::pair<std::string, std::int64_t>, TuningRun> ValidationRuns(Variant variant) const;
  void InsertValidation(Variant variant, const TuningRun& run);

 private:
  void CreateTables();
  void InsertRun(const std::string& table, Variant variant, int evaluation, const TuningRun& run);
  std::vector<TuningRun> ReadRuns(const std::string& where_sql, Variant variant,
                                  int evaluation) const;
  std::vector<TuningLoop> ReadLoops(Variant variant, int evaluation) const;

  SqliteFile file_;
  const TuningFile& tuning_;
  std::vector<std::string> parameter_columns_, rms_columns_;
};

/// What TuneVariant reports after each evaluation: the record, its runs, whether it was read
/// from the database rather than run, and the search so far.
struct TuningProgress {
  const StoredEvaluation& evaluation;
  bool replayed;
  const TuneResult& result;
};

/// Tunes `variant`: Tune over the tuning's parameters, each candidate's evaluation set made by
/// `runner`, its loops analysed (AnalyzeCandidateLoops) and scored (Score) — or, when `database`
/// holds that evaluation already, read back from it (refused, naming it, if the stored candidate's
/// values are not those the search asks for now) — each new one stored as it finishes.
TuneResult TuneVariant(const TuningFile& tuning, Variant variant, const CandidateRunner& runner,
                       TuningDatabase* database,
                       const std::function<void(const TuningProgress&)>& on_evaluation = {});

/// --validate: the candidate on the tuning's validation scenarios × `samples` fresh plants and
/// chain seeds (ValidationSeed), those stored in `database` read back, the others made by
/// `runner` and stored as each finishes. Scenario-major.
std::vector<TuningRun> ValidateCandidate(const TuningFile& tuning, Variant variant,
                                         const std::vector<double>& values, std::int64_t samples,
                                         const CandidateRunner& runner, TuningDatabase* database);

}  // namespace blocksim
