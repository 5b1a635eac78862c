#include "diagrams/tuning_database.h"

#include <chrono>
#include <stdexcept>

#include "framework/format.h"

namespace blocksim {

namespace {
const char* kInUse = "one tuning at a time per database (wait for it, or use another --db)";
const std::vector<std::string> kTables = {"evaluations", "loops", "runs", "tuning", "validation"};
}  // namespace

TuningDatabase::TuningDatabase(const std::string& path, const TuningFile& tuning)
    : file_(path, kInUse), tuning_(tuning) {
  for (const TuningParameter& p : tuning.parameters) parameter_columns_.push_back(p.name);
  for (int j = 1; j <= tuning.study.num_joints(); ++j)
    rms_columns_.push_back("rms_q" + std::to_string(j) + "_rad");
  // Read only, before anything is written: another program's file or another tuning's is
  // refused as it is.
  const std::vector<std::string> tables = file_.CheckTables([&](const auto& found) {
    if (found.empty()) return;
    if (found != kTables || file_.ColumnsOf("tuning") != std::vector<std::string>{"key", "value"}) {
      throw std::runtime_error("'" + path + "' is not a blocksim tuning database (its tables: " +
                               JoinList(found) + "); it was left as it is: use another --db");
    }
    if (const std::string d = file_.SettingsDifferences("tuning", tuning.Identity(), "tuning file");
        !d.empty()) {
      throw std::runtime_error("database '" + path +
                               "' holds another tuning's evaluations; it differs in:" + d +
                               "\n(use another --db, or remove the file)");
    }
  });
  if (tables.empty()) CreateTables();
}

void TuningDatabase::CreateTables() {
  std::string evaluations =
      "CREATE TABLE evaluations (variant TEXT NOT NULL, evaluation INTEGER NOT NULL, "
      "stage INTEGER NOT NULL";
  for (const auto& c : parameter_columns_) evaluations += ", " + QuotedName(c) + " REAL NOT NULL";
  evaluations +=
      ", objective REAL, \"constraint\" REAL NOT NULL, feasible INTEGER NOT NULL, note TEXT NOT "
      "NULL, wall_s REAL NOT NULL, PRIMARY KEY (variant, evaluation))";
  auto runs = [&](const std::string& table, const std::string& key) {
    std::string sql =
        "CREATE TABLE " + table + " (variant TEXT NOT NULL, " + key +
        "scenario TEXT NOT NULL, sample_index INTEGER NOT NULL, seed INTEGER NOT NULL";
    for (const auto& c : rms_columns_) sql += ", " + QuotedName(c) + " REAL";
    sql +=
        ", max_abs_error_rad REAL, diverged INTEGER NOT NULL, stop_time_s REAL NOT NULL, "
        "reason TEXT NOT NULL, wall_s REAL NOT NULL, PRIMARY KEY (variant, " +
        (key.empty() ? std::string() : "evaluation, ") + "scenario, sample_index))";
    return sql;
  };
  const std::string loops =
      "CREATE TABLE loops (variant TEXT NOT NULL, evaluation INTEGER NOT NULL, scenario TEXT NOT "
      "NULL, loop_radius REAL, delay_margin_s REAL, disk_margin REAL, error TEXT NOT NULL, wall_s "
      "REAL NOT NULL, PRIMARY KEY (variant, evaluation, scenario))";
  file_.Exec("BEGIN IMMEDIATE; " + evaluations + "; " +
             runs("runs", "evaluation INTEGER NOT NULL, ") + "; " + runs("validation", "") + "; " +
             loops + ";");
  file_.CreateSettings("tuning", tuning_.Identity());
  file_.Exec("COMMIT");
}

void TuningDatabase::InsertRun(const std::string& table, Variant variant, int evaluation,
                               const TuningRun& r) {
  const bool evaluated = evaluation >= 0;
  std::string sql = "INSERT INTO " + table + " (variant, " + (evaluated ? "evaluation, " : "") +
                    "scenario, sample_index, seed";
  for (const auto& c : rms_columns_) sql += ", " + QuotedName(c);
  sql += ", max_abs_error_rad, diverged, stop_time_s, reason, wall_s) VALUES (?, ";
  sql += evaluated ? "?, " : "";
  sql += "?, ?, ?";
  for (std::size_t k = 0; k < rms_columns_.size(); ++k) sql += ", ?";
  sql += ", ?, ?, ?, ?, ?)";
  SqliteStatement insert(file_.db(), sql, file_.path());
  int i = 1;
  insert.Bind(i++, VariantName(variant));
  if (evaluated) insert.Bind(i++, static_cast<std::int64_t>(evaluation));
  insert.Bind(i++, r.scenario);
  insert.Bind(i++, r.sample_index);
  insert.Bind(i++, static_cast<std::int64_t>(r.seed));  // its 64 bits as they are
  for (Eigen::Index j = 0; j < static_cast<Eigen::Index>(rms_columns_.size()); ++j)
    insert.Bind(i++, j < r.rms_rad.size() ? r.rms_rad[j] : NAN);
  insert.Bind(i++, r.max_abs_error_rad);
  insert.Bind(i++, static_cast<std::int64_t>(r.diverged));
  insert.Bind(i++, r.stop_time_s);
  insert.Bind(i++, r.reason);
  insert.Bind(i++, r.wall_s);
  insert.Step();
}

void TuningDatabase::Insert(Variant variant, const StoredEvaluation& e) {
  const TuneRecord& rec = e.record;
  std::string sql = "INSERT INTO evaluations (variant, evaluation, stage";
  for (const auto& c : parameter_columns_) sql += ", " + QuotedName(c);
  sql += ", objective, \"constraint\", feasible, note, wall_s) VALUES (?, ?, ?";
  for (std::size_t k = 0; k < parameter_columns_.size(); ++k) sql += ", ?";
  sql += ", ?, ?, ?, ?, ?)";
  file_.Exec("BEGIN IMMEDIATE");
  try {
    SqliteStatement insert(file_.db(), sql, file_.path());
    int i = 1;
    insert.Bind(i++, VariantName(variant));
    insert.Bind(i++, static_cast<std::int64_t>(rec.index));
    insert.Bind(i++, static_cast<std::int64_t>(rec.stage));
    for (double v : rec.values) insert.Bind(i++, v);
    insert.Bind(i++, rec.evaluation.objective);
    insert.Bind(i++, rec.evaluation.constraint);
    insert.Bind(i++, static_cast<std::int64_t>(rec.evaluation.Feasible()));
    insert.Bind(i++, rec.evaluation.note);
    insert.Bind(i++, e.wall_s);
    insert.Step();
    for (const TuningRun& r : e.runs) InsertRun("runs", variant, rec.index, r);
    for (const TuningLoop& l : e.loops) {
      SqliteStatement loop(file_.db(),
                           "INSERT INTO loops (variant, evaluation, scenario, loop_radius, "
                           "delay_margin_s, disk_margin, error, wall_s) VALUES (?, ?, ?, ?, ?, ?, "
                           "?, ?)",
                           file_.path());
      int k = 1;
      loop.Bind(k++, VariantName(variant));
      loop.Bind(k++, static_cast<std::int64_t>(rec.index));
      loop.Bind(k++, l.scenario);
      loop.Bind(k++, l.loop_radius);
      loop.Bind(k++, l.delay_margin_s);
      loop.Bind(k++, l.disk_margin);
      loop.Bind(k++, l.error);
      loop.Bind(k++, l.wall_s);
      loop.Step();
    }
    file_.Exec("COMMIT");
  } catch (...) {
    file_.Exec("ROLLBACK");
    throw;
  }
}

std::vector<TuningRun> TuningDatabase::ReadRuns(const std::string& table, Variant variant,
                                                int evaluation) const {
  std::string sql = "SELECT scenario, sample_index, seed";
  for (const auto& c : rms_columns_) sql += ", " + QuotedName(c);
  sql += ", max_abs_error_rad, diverged, stop_time_s, reason, wall_s FROM " + table +
         " WHERE variant = ?" + (evaluation >= 0 ? " AND evaluation = ?" : "") + " ORDER BY rowid";
  SqliteStatement read(file_.db(), sql, file_.path());
  read.Bind(1, VariantName(variant));
  if (evaluation >= 0) read.Bind(2, static_cast<std::int64_t>(evaluation));
  std::vector<TuningRun> runs;
  while (read.Step()) {
    TuningRun r;
    int c = 0;
    r.scenario = read.Text(c++);
    r.sample_index = read.Int(c++);
    r.seed = static_cast<std::uint64_t>(read.Int(c++));
    r.rms_rad.resize(static_cast<Eigen::Index>(rms_columns_.size()));
    for (Eigen::Index j = 0; j < r.rms_rad.size(); ++j) r.rms_rad[j] = read.Real(c++);
    r.max_abs_error_rad = read.Real(c++);
    r.diverged = read.Int(c++) != 0;
    r.stop_time_s = read.Real(c++);
    r.reason = read.Text(c++);
    r.wall_s = read.Real(c++);
    runs.push_back(std::move(r));
  }
  return runs;
}

std::vector<TuningLoop> TuningDatabase::ReadLoops(Variant variant, int evaluation) const {
  SqliteStatement read(file_.db(),
                       "SELECT scenario, loop_radius, delay_margin_s, disk_margin, error, wall_s "
                       "FROM loops WHERE variant = ? AND evaluation = ? ORDER BY rowid",
                       file_.path());
  read.Bind(1, VariantName(variant));
  read.Bind(2, static_cast<std::int64_t>(evaluation));
  std::vector<TuningLoop> loops;
  while (read.Step()) {
    TuningLoop& l = loops.emplace_back();
    l.scenario = read.Text(0);
    l.loop_radius = read.Real(1);
    l.delay_margin_s = read.Real(2);
    l.disk_margin = read.Real(3);
    l.error = read.Text(4);
    l.wall_s = read.Real(5);
  }
  return loops;
}

std::map<int, StoredEvaluation> TuningDatabase::Evaluations(Variant variant) const {
  std::string sql = "SELECT evaluation, stage";
  for (const auto& c : parameter_columns_) sql += ", " + QuotedName(c);
  sql += ", objective, \"constraint\", note, wall_s FROM evaluations WHERE variant = ?";
  SqliteStatement read(file_.db(), sql, file_.path());
  read.Bind(1, VariantName(variant));
  std::map<int, StoredEvaluation> stored;
  while (read.Step()) {
    StoredEvaluation e;
    int c = 0;
    e.record.index = static_cast<int>(read.Int(c++));
    e.record.stage = static_cast<int>(read.Int(c++));
    for (std::size_t k = 0; k < parameter_columns_.size(); ++k)
      e.record.values.push_back(read.Real(c++));
    e.record.evaluation.objective = read.Real(c++);
    e.record.evaluation.constraint = read.Real(c++);
    e.record.evaluation.note = read.Text(c++);
    e.wall_s = read.Real(c++);
    stored[e.record.index] = std::move(e);
  }
  for (auto& [index, e] : stored) {
    e.runs = ReadRuns("runs", variant, index);
    e.loops = ReadLoops(variant, index);
  }
  return stored;
}

std::map<std::pair<std::string, std::int64_t>, TuningRun> TuningDatabase::ValidationRuns(
    Variant variant) const {
  std::map<std::pair<std::string, std::int64_t>, TuningRun> runs;
  for (TuningRun& r : ReadRuns("validation", variant, -1))
    runs[{r.scenario, r.sample_index}] = std::move(r);
  return runs;
}

void TuningDatabase::InsertValidation(Variant variant, const TuningRun& run) {
  InsertRun("validation", variant, -1, run);  // autocommit: its own transaction
}

TuneResult TuneVariant(const TuningFile& tuning, Variant variant, const CandidateRunner& runner,
                       TuningDatabase* database,
                       const std::function<void(const TuningProgress&)>& on_evaluation) {
  const std::map<int, StoredEvaluation> stored =
      database ? database->Evaluations(variant) : std::map<int, StoredEvaluation>{};
  StoredEvaluation latest;  // what the objective ran or read, for on_record
  bool replayed = false;
  const TuneObjective objective = [&](int index, const std::vector<double>& values) {
    if (const auto found = stored.find(index); found != stored.end()) {
      if (found->second.record.values != values) {
        throw std::runtime_error(
            "the database's evaluation " + std::to_string(index) + " of " + VariantName(variant) +
            " was of other values than the search asks for now (was NLopt or the code changed?): "
            "use another --db");
      }
      latest = found->second;
      replayed = true;
      return latest.record.evaluation;
    }
    const auto start = std::chrono::steady_clock::now();
    latest = StoredEvaluation{};
    latest.runs = runner(EvaluationSet(tuning, variant, values), {}, {});
    latest.loops = AnalyzeCandidateLoops(tuning, variant, values);
    latest.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    replayed = false;
    return Score(tuning, latest.runs, latest.loops);
  };
  const auto on_record = [&](const TuneResult& result) {
    latest.record = result.records.back();
    if (database && !replayed) database->Insert(variant, latest);
    if (on_evaluation) on_evaluation(TuningProgress{latest, replayed, result});
  };
  return Tune(tuning.SearchSpace(), objective, tuning.options, on_record);
}

std::vector<TuningRun> ValidateCandidate(const TuningFile& tuning, Variant variant,
                                         const std::vector<double>& values, std::int64_t samples,
                                         const CandidateRunner& runner, TuningDatabase* database) {
  if (samples < 1)
    throw std::invalid_argument("validation samples = " + std::to_string(samples) +
                                ", must be >= 1");
  const auto stored = database ? database->ValidationRuns(variant)
                               : std::map<std::pair<std::string, std::int64_t>, TuningRun>{};
  const auto skip = [&](const TuningRun& r) {
    return stored.count({r.scenario, r.sample_index}) > 0;
  };
  const auto store = [&](const TuningRun& r) {
    if (database) database->InsertValidation(variant, r);
  };
  const std::vector<TuningRun> ran = runner(
      {variant, values, tuning.validate_scenarios, samples, ValidationSeed(tuning)}, skip, store);
  // Every run, stored or new, scenario-major.
  std::map<std::pair<std::string, std::int64_t>, TuningRun> all = stored;
  for (const TuningRun& r : ran) all[{r.scenario, r.sample_index}] = r;
  std::vector<TuningRun> runs;
  for (const std::string& scenario : tuning.validate_scenarios)
    for (std::int64_t i = 0; i < samples; ++i) runs.push_back(all.at({scenario, i}));
  return runs;
}

}  // namespace blocksim
