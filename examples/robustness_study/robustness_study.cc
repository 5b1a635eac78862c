// Runs a robustness study (a YAML file, e.g. studies/robustness.yaml): every cell (scenario ×
// variant) on samples_per_cell perturbed plants, the results in SQLite, one row per sample,
// committed as each finishes. Run it again on the same database to resume; under `mpirun -n K`
// the samples are spread over the ranks. Then prints and writes the summary per cell and draws
// box plots of the RMS. A study of a robot from a URDF file (`robot:`) runs the same way:
//   build/examples/robustness_study studies/robustness.yaml --samples 20 --db /tmp/s.sqlite
//   build/examples/robustness_study studies/three_link_robustness.yaml

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <thread>

#include "diagrams/study_database.h"
#include "examples/common/command_line.h"
#include "examples/common/external_tools.h"
#include "examples/common/interrupt.h"
#include "examples/common/progress.h"
#include "examples/common/ranks.h"
#include "examples/common/text_output.h"
#include "examples/robustness_study/study_runner.h"
#include "framework/memory.h"

namespace fs = std::filesystem;
using namespace blocksim;

namespace {

struct CellSummary {
  std::string cell;
  int samples = 0, diverged = 0;
  std::vector<std::vector<double>> rms;  // per joint, of the samples that did not diverge
};

std::vector<CellSummary> Summarize(const Study& study, const std::vector<StudyRow>& rows,
                                   const std::vector<std::string>& columns) {
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(columns.begin(), columns.end(), name) - columns.begin());
  };
  const int n = study.num_joints();
  std::vector<std::size_t> rms_columns;
  for (int j = 1; j <= n; ++j) rms_columns.push_back(column("rms_q" + std::to_string(j) + "_rad"));
  const std::size_t div = column("diverged");
  std::vector<CellSummary> cells;
  for (const StudyCell& c : study.Cells())
    cells.push_back({c.Name(), 0, 0, std::vector<std::vector<double>>(n)});
  for (const StudyRow& row : rows) {
    for (CellSummary& s : cells) {
      if (s.cell != row.cell) continue;
      ++s.samples;
      if (row.values[div] != 0) {
        ++s.diverged;
      } else {
        for (int j = 0; j < n; ++j) s.rms[j].push_back(row.values[rms_columns[j]]);
      }
    }
  }
  return cells;
}

std::string SummaryTable(const std::vector<CellSummary>& cells, int n) {
  std::ostringstream md;
  md << "| cell | samples | diverged |";
  for (int j = 1; j <= n; ++j) md << " link " << j << " median | p95 | max |";
  md << "\n|---|---|---|";
  for (int j = 1; j <= n; ++j) md << "---|---|---|";
  md << "\n";
  for (const CellSummary& s : cells) {
    char rate[32];
    std::snprintf(rate, sizeof rate, "%.1f %%", s.samples ? 100.0 * s.diverged / s.samples : 0.0);
    md << "| " << s.cell << " | " << s.samples << " | " << rate;
    for (int j = 0; j < n; ++j) {
      md << " | " << Sci(Quantile(s.rms[j], 0.5)) << " | " << Sci(Quantile(s.rms[j], 0.95))
         << " | " << Sci(s.rms[j].empty() ? NAN : *std::max_element(s.rms[j].begin(), s.rms[j].end()));
    }
    md << " |\n";
  }
  return md.str();
}

void WriteSummaryCsv(const fs::path& path, const std::vector<CellSummary>& cells, int n) {
  std::ostringstream out;
  out.precision(17);
  out << "cell,samples,diverged,divergence_rate";
  for (int j = 1; j <= n; ++j) {
    for (const char* statistic : {"median", "p95", "max"})
      out << ",rms_q" << j << "_" << statistic << "_rad";
  }
  out << "\n";
  for (const CellSummary& s : cells) {
    out << s.cell << ',' << s.samples << ',' << s.diverged << ','
        << (s.samples ? static_cast<double>(s.diverged) / s.samples : 0.0);
    for (int j = 0; j < n; ++j) {
      const auto& v = s.rms[j];
      out << ',' << Quantile(v, 0.5) << ',' << Quantile(v, 0.95) << ','
          << (v.empty() ? NAN : *std::max_element(v.begin(), v.end()));
    }
    out << '\n';
  }
  WriteFileAtomically(path, out.str());
}

// Box plots of the RMS per variant, one panel per scenario and link (gnuplot; log scale).
bool DrawBoxPlots(const fs::path& out, const Study& study, const std::vector<CellSummary>& cells) {
  const fs::path data = out / "rms_boxplots.csv", script = out / "rms_boxplots.gp",
                 png = out / "rms_boxplots.png";
  const int n = study.num_joints();
  std::size_t rows = 0;
  for (const auto& c : cells)
    for (const auto& joint : c.rms) rows = std::max(rows, joint.size());
  {
    std::ostringstream csv;
    csv.precision(17);
    for (std::size_t k = 0; k < cells.size(); ++k)
      for (int j = 0; j < n; ++j) csv << (k || j ? "," : "") << cells[k].cell << " q" << j + 1;
    csv << "\n";
    for (std::size_t r = 0; r < rows; ++r) {
      for (std::size_t k = 0; k < cells.size(); ++k) {
        for (int j = 0; j < n; ++j) {
          csv << (k || j ? "," : "");
          if (r < cells[k].rms[j].size()) csv << cells[k].rms[j][r];
          else csv << "NaN";
        }
      }
      csv << "\n";
    }
    WriteFileAtomically(data, csv.str());
  }
  const int variants = static_cast<int>(study.variants.size());
  std::ostringstream gp;
  gp << "set terminal pngcairo size " << 550 * n << "," << 330 * study.scenarios.size()
     << " font 'Sans,9'\n"
     << "set output '" << png.string()
     << "'\nset datafile separator comma\nset datafile missing 'NaN'\n"
     << "set termoption noenhanced\nset style data boxplot\nset style boxplot outliers pointtype "
        "7\nset pointsize 0.3\n"
     << "set logscale y\nset format y '%.0e'\nset grid y\nunset key\nset border 2\n"
     << "set xtics (";
  for (int v = 0; v < variants; ++v)
    gp << (v ? ", " : "") << "'" << VariantName(study.variants[v]) << "' " << v + 1;
  gp << ") scale 0.0 nomirror\nset xrange [0.3:" << variants + 0.7 << "]\n"
     << "set multiplot layout " << study.scenarios.size() << "," << n
     << " title 'RMS tracking error over "
     << "the perturbed plants (diverged samples left out)'\n";
  for (std::size_t s = 0; s < study.scenarios.size(); ++s) {
    for (int j = 0; j < n; ++j) {
      gp << "set title '" << study.scenarios[s] << ", link " << j + 1 << "'\nset ylabel 'RMS [rad]'\nplot ";
      for (int v = 0; v < variants; ++v) {
        const std::size_t k = s * variants + v;
        gp << (v ? ", " : "") << "'" << data.string() << "' using (" << v + 1
           << "):" << n * k + j + 1 << " lc " << v + 1;
      }
      gp << "\n";
    }
  }
  gp << "unset multiplot\n";
  WriteFileAtomically(script, gp.str());
  return DrawFigure(script, png);
}

// The samples to run are listed in memory before the first one runs (a StudyItem each, and the
// finished ones in a set): a study may list at most what a quarter of this machine's memory
// holds, which also keeps every count far inside an int64.
void CheckSampleCount(const Study& study, std::size_t cells) {
  const double budget = MemoryBudgetBytes();
  constexpr double kBytesPerSample = sizeof(StudyItem) + 64;  // the item, and its entry in the set
  const auto limit = static_cast<std::int64_t>(budget / kBytesPerSample);
  const auto n = static_cast<std::int64_t>(cells);
  if (study.samples_per_cell > limit / n) {
    std::ostringstream why;
    why << study.samples_per_cell << " samples per cell × " << n
        << " cells is more than this machine can "
        << "list: at most " << limit << " samples in all (a quarter of its "
        << static_cast<long long>(4 * budget / (1 << 30)) << " GiB)";
    throw std::invalid_argument(why.str());
  }
}

// Opens the study's database and the output folder; on failure says why and returns null.
// Bad input writes nothing: a database this call created is removed again when --out cannot
// be made (a file in its path, no permission).
std::unique_ptr<StudyDatabase> OpenOutputs(const Study& study, const std::string& out) {
  std::error_code ignored;
  const bool database_existed = fs::exists(study.database, ignored);
  try {
    auto database = std::make_unique<StudyDatabase>(study.database, study);
    try {
      fs::create_directories(out);
    } catch (const fs::filesystem_error& e) {
      throw std::runtime_error("cannot create the output folder '" + out +
                               "': " + e.code().message());
    }
    return database;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    if (!database_existed) fs::remove(study.database, ignored);
    return nullptr;
  }
}

// The samples the database does not hold yet, cell by cell; `already` counts the others.
std::vector<StudyItem> SamplesToRun(const Study& study, const std::vector<StudyCell>& cells,
                                    const StudyDatabase& database, std::int64_t* already) {
  std::vector<StudyItem> items;
  const auto finished = database.Finished();
  for (int c = 0; c < static_cast<int>(cells.size()); ++c) {
    for (std::int64_t i = 0; i < study.samples_per_cell; ++i) {
      if (finished.count({cells[c].Name(), i}))
        ++*already;
      else
        items.push_back({c, i});
    }
  }
  return items;
}

struct Arguments {
  std::string study_path, db, out = "out/robustness";
  std::int64_t samples = 0;
  int jobs = 0;
};

// The command line and the study file it names; an exit code if the program is to stop.
std::optional<int> ReadArguments(int argc, char** argv, const Ranks& ranks, Arguments& a,
                                 Study& study) {
  CommandLine app("Runs a robustness study: the paper's controllers on perturbed plants");
  app.Add("study", a.study_path, "the study file (YAML)").Required();
  app.Add("--samples", a.samples, "samples per cell (overrides the file's)");
  app.Add("--db", a.db, "the results database (overrides the file's)");
  app.Add("--jobs", a.jobs, "threads per process (default: every core; under mpirun: 1)");
  app.Add("--out", a.out, "folder for summary.csv and the box plots").ShowDefault();
  if (const auto exit_code = app.Parse(argc, argv)) return exit_code;
  try {
    if (app.Given("--samples") && a.samples < 1)
      throw std::invalid_argument("--samples " + std::to_string(a.samples) + ": must be >= 1");
    if (a.jobs < 0)
      throw std::invalid_argument("--jobs " + std::to_string(a.jobs) + ": must be >= 0");
    study = LoadStudy(a.study_path);
    if (ranks.owner()) PrintWarnings(study.robot.warnings);
    if (a.samples > 0) study.samples_per_cell = a.samples;
    if (!a.db.empty()) study.database = a.db;
    CheckSampleCount(study, study.Cells().size());
  } catch (const std::exception& e) {
    std::cerr << ranks.ErrorPrefix() << "error: " << e.what() << "\n";
    return 2;
  }
  return std::nullopt;
}

int Main(int argc, char** argv, const Ranks& ranks) {
  const bool owner = ranks.owner(), mpi = ranks.mpi;
  Arguments args;
  Study study;
  // Every rank reads the study; any rank's failure (or --help) stops all of them together.
  const std::optional<int> exit_code = ReadArguments(argc, argv, ranks, args, study);
  const std::string& out = args.out;
  const std::string& study_path = args.study_path;
  const int jobs = args.jobs;
  const int threads = jobs > 0 ? jobs
                      : mpi    ? 1
                               : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));

  std::unique_ptr<StudyDatabase> database;
  std::vector<StudyItem> items;
  int status = exit_code.value_or(0);
  if (owner && !exit_code) {
    database = OpenOutputs(study, out);
    status = database ? 0 : 2;
  }
  if ((status = ShareStatus(ranks, status)) != 0 || exit_code) return status;
  const std::vector<StudyCell> cells = study.Cells();

  std::int64_t already = 0;
  if (owner) {
    ExitOnInterrupt("robustness_study", "samples", study.database);
    items = SamplesToRun(study, cells, *database, &already);
    std::fprintf(stderr, "%s: %zu cells × %lld samples, %lld already in %s, %zu to run on %d %s\n",
                 study_path.c_str(), cells.size(), static_cast<long long>(study.samples_per_cell),
                 static_cast<long long>(already), study.database.c_str(), items.size(),
                 mpi ? ranks.size : threads, mpi ? "ranks" : "threads");
  }
  Progress progress(static_cast<std::int64_t>(cells.size()) * study.samples_per_cell, already);
  const auto start = std::chrono::steady_clock::now();
  double sink_s = 0;    // the database's share of the time
  double sample_s = 0;  // the samples' own time, summed over the workers
  const StudyResultSink sink = [&](int cell, const MonteCarloResult& r) {
    const auto t0 = std::chrono::steady_clock::now();
    database->Insert(cells[cell].Name(), r);
    sink_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    sample_s += r.wall_s;
    CountStored();
    progress.Count();
  };
  try {
    if (!mpi) {
      RunStudyOnThreads(study, items, threads, sink);
    } else if (owner) {
      RunStudyOnRanks(study, items, threads, sink);
    } else {
      ServeStudy(study);
    }
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return AbortRanks(ranks, 1);
  }
  if (!owner) return 0;
  const double run_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  try {
    const std::vector<CellSummary> summary = Summarize(study, database->Rows(), database->value_columns());
    std::cout << SummaryTable(summary, study.num_joints());
    WriteSummaryCsv(fs::path(out) / "summary.csv", summary, study.num_joints());
    const bool drawn = DrawBoxPlots(out, study, summary);
    // What the workers did not spend inside samples: scheduling, the database, idle ends.
    const int workers = threads * ranks.size;
    const double machinery = !items.empty() && run_s > 0 ? 1 - sample_s / (workers * run_s) : 0;
    std::fprintf(stderr,
                 "%zu samples in %.1f s on %d workers (%.2f samples/s; database %.2f s; machinery "
                 "and idle %.1f %% of the workers' time); wrote %s/summary.csv%s\n",
                 items.size(), run_s, workers, items.empty() ? 0.0 : items.size() / run_s, sink_s,
                 100 * machinery, out.c_str(),
                 drawn ? (", " + out + "/rms_boxplots.png").c_str() : " (no figure: gnuplot failed)");
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return RunOnRanks(argc, argv, Main); }
