#pragma once
// reproduce_paper's tables and files: the per-run report log, the paper's tables beside ours,
// the runs the paper does not report, the ablation, summary.csv and report.md.
#include <cstdint>
#include <string>
#include <vector>

#include "examples/reproduce_paper/paper_runs.h"
#include "framework/log.h"
#include "multibody/kinematics.h"

namespace blocksim {

/// The per-run log a reader opens: time, q, qd, error, V, current, Cartesian position (measured
/// and reference), estimates, the mean W2 per joint, every `every`-th sample of the 1 kHz log.
Log ReportLog(const RunResult& r, const TwoLinkKinematics& kinematics, int every);

/// Tables 3 and 4 (paper_tables.h's rows): our RMS and the paper's, each also in % of the
/// table's first row; with a measurement chain other than ideal, the ideal run's RMS beside it.
/// Then the runs the paper does not report, and with a chain the ablation (noise seed `seed`).
/// `tuned`: the tables' runs are those with gains for the chain, and the chain's runs with
/// CONTROL.md's gains and ours over the paper's are beside them.
std::string ResultTables(const Runs& runs, const std::vector<Job>& jobs, const std::string& sensors,
                         std::uint64_t seed, bool tuned = false);

/// summary.csv: one row per run of the tables, and how it ended.
std::string SummaryCsv(const std::vector<Job>& jobs, const std::vector<RunResult>& results);

/// What report.md says besides the tables.
struct ReportSettings {
  std::string plant, sensors, integrator, integrator_detail, controller;
  std::uint64_t seed = 0;
  double period_s = 0, preroll_s = 0, runs_s = 0, total_s = 0;
  std::size_t runs = 0;
  int threads = 0, log_every = 0;
};

/// report.md: the settings, the tables, the figures drawn and where the logs are.
std::string ReportMarkdown(const ReportSettings& s, const std::string& tables,
                           const std::vector<std::string>& figures);

}  // namespace blocksim
