#include "examples/reproduce_paper/paper_report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "examples/common/text_output.h"
#include "examples/reproduce_paper/paper_tables.h"

namespace blocksim {

Log ReportLog(const RunResult& r, const TwoLinkKinematics& kinematics, int every) {
  Log log;
  log.column_names = {"q1", "q2", "qd1", "qd2", "e1", "e2",   "V1",   "V2",      "i1",
                      "i2", "x",  "y",   "xd",  "yd", "chi1", "chi2", "Tf_hat1", "Tf_hat2"};
  for (const auto& name : r.estimates.column_names) log.column_names.push_back(name);
  log.column_names.push_back("W2_1_mean");
  log.column_names.push_back("W2_2_mean");
  const Log& t = r.tracking;
  auto col = [&](const char* name) { return t.ColumnIndex(name); };
  const int q1 = col("q1"), qd1 = col("qd1"), v1 = col("V1"), i1 = col("i1"), chi1 = col("chi1"),
            tf1 = col("Tf_hat1");
  for (std::size_t k = 0; k < t.num_samples(); k += every) {
    log.times.push_back(t.times[k]);
    const Eigen::Vector2d q(t.value(k, q1), t.value(k, q1 + 1)),
        qd(t.value(k, qd1), t.value(k, qd1 + 1));
    const Eigen::Vector2d x = kinematics.Forward(q), xd = kinematics.Forward(qd);
    for (double v :
         {q[0], q[1], qd[0], qd[1], q[0] - qd[0], q[1] - qd[1], t.value(k, v1), t.value(k, v1 + 1),
          t.value(k, i1), t.value(k, i1 + 1), x[0], x[1], xd[0], xd[1], t.value(k, chi1),
          t.value(k, chi1 + 1), t.value(k, tf1), t.value(k, tf1 + 1)}) {
      log.values.push_back(v);
    }
    const std::size_t w = k / every;  // the estimates and weights are logged every `every` samples
    for (int c = 0; c < r.estimates.width(); ++c)
      log.values.push_back(w < r.estimates.num_samples() ? r.estimates.value(w, c) : NAN);
    log.values.push_back(w < r.w2.num_samples() ? r.w2.sample(w).head(49).mean() : NAN);
    log.values.push_back(w < r.w2.num_samples() ? r.w2.sample(w).tail(49).mean() : NAN);
  }
  return log;
}

namespace {

std::string Diverged(const RunResult& r) {
  char text[64];
  std::snprintf(text, sizeof text, "diverged at t = %.3f s", r.stop_time_s);
  return text;
}

// With tuned gains the table shows, per cell: the run with the variant's gains for the chain,
// the chain with CONTROL.md's gains, ideal, and the paper — and how far ours lands from it.
std::string PaperTableMarkdown(const Runs& runs, const std::string& sensors, bool tuned,
                               const PaperTable& table) {
  const PaperRow& reference = table.rows.front();
  const RunResult* ref = runs.Find(sensors, reference.scenario, reference.variant, tuned);
  const bool beside_ideal = sensors != "ideal";
  std::ostringstream md;
  md << "### " << table.title << (beside_ideal ? ", sensors `" + sensors + "`" : "")
     << (tuned ? ", gains tuned for the chain" : "") << "\n\n"
     << "| Control system | Link1 (rad) | Link2 (rad) | Link1 (%) | Link2 (%) | "
     << (tuned ? "CONTROL.md gains Link1 (rad) | CONTROL.md gains Link2 (rad) | " : "")
     << (beside_ideal ? "ideal Link1 (rad) | ideal Link2 (rad) | " : "")
     << "paper Link1 (rad) | paper Link2 (rad) | paper Link1 (%) | paper Link2 (%) |"
     << (tuned ? " ours/paper Link1 | ours/paper Link2 |" : "") << "\n|---|";
  const int columns = 8 + (beside_ideal ? 2 : 0) + (tuned ? 4 : 0);
  for (int c = 0; c < columns; ++c) md << "---|";
  md << "\n";
  auto pair = [&](const RunResult* r) {
    for (int j = 0; j < 2; ++j) md << " | " << (r ? Sci(r->rms_rad[j]) : "");
  };
  bool any = false;
  for (const PaperRow& row : table.rows) {
    const RunResult* r = runs.Find(sensors, row.scenario, row.variant, tuned);
    if (!r) continue;
    any = true;
    const std::string label = row.variant + (row.scenario == "circle_dist" ? " (disturbance)" : "");
    md << "| " << label << (r->diverged ? " (" + Diverged(*r) + ")" : "");
    pair(r);
    for (int j = 0; j < 2; ++j)
      md << " | "
         << (ref && ref->rms_rad[j] > 0 ? OneDecimal(100 * r->rms_rad[j] / ref->rms_rad[j]) : "");
    if (tuned) {
      const RunResult* untuned = runs.Find(sensors, row.scenario, row.variant);
      md << " | "
         << (untuned && untuned->diverged ? Diverged(*untuned)
                                          : (untuned ? Sci(untuned->rms_rad[0]) : ""))
         << " | " << (untuned && !untuned->diverged ? Sci(untuned->rms_rad[1]) : "");
    }
    if (beside_ideal) pair(runs.Find("ideal", row.scenario, row.variant));
    for (int j = 0; j < 2; ++j) md << " | " << Sci(row.rms_rad[j]);
    for (int j = 0; j < 2; ++j)
      md << " | " << OneDecimal(100 * row.rms_rad[j] / reference.rms_rad[j]);
    if (tuned) {
      for (int j = 0; j < 2; ++j) {
        char ratio[32];
        std::snprintf(ratio, sizeof ratio, "%.2f", r->rms_rad[j] / row.rms_rad[j]);
        md << " | " << (r->diverged ? "" : ratio);
      }
    }
    md << " |\n";
  }
  md << "\n% columns are relative to " << reference.variant << " on " << reference.scenario
     << (beside_ideal ? " with the same sensors" : "") << (tuned ? " and tuned gains" : "") << ".";
  if (beside_ideal) md << " A diverged run's RMS is over the samples before it stopped.";
  md << "\n\n";
  return any ? md.str() : "";
}

std::string ExtraTable(const Runs& runs, const std::vector<Job>& jobs, const std::string& sensors) {
  const bool beside_ideal = sensors != "ideal";
  std::ostringstream md;
  md << "### Runs the paper does not report\n\n"
     << "| scenario | variant | Link1 (rad) | Link2 (rad) | "
     << (beside_ideal
             ? "ideal Link1 (rad) | ideal Link2 (rad) | note |\n|---|---|---|---|---|---|---|\n"
             : "note |\n|---|---|---|---|---|\n");
  bool any = false;
  for (const Job& job : jobs) {
    const std::string variant = VariantName(job.variant);
    if (!job.main || PaperRms(job.scenario->name, variant)) continue;
    const RunResult& r = *runs.Find(job.sensors, job.scenario->name, variant, job.tuned);
    any = true;
    md << "| " << r.scenario << " | " << r.variant << " | " << Sci(r.rms_rad[0]) << " | "
       << Sci(r.rms_rad[1]) << " | ";
    if (beside_ideal) {
      const RunResult* ideal = runs.Find("ideal", job.scenario->name, variant);
      for (int j = 0; j < 2; ++j) md << (ideal ? Sci(ideal->rms_rad[j]) : "") << " | ";
    }
    md << (r.diverged ? r.stop_reason : "") << " |\n";
  }
  return any ? md.str() + "\n" : "";
}

// The sine's RMS with each effect of the measurement chain alone and all together: which
// effect sets the error floor.
std::string AblationTable(const Runs& runs, std::uint64_t seed) {
  std::ostringstream md;
  md << "### Ablation: the sine command, one effect of the measurement chain at a time\n\n"
     << "| effects on |";
  for (const auto& v : AblationVariants())
    md << " " << v << " Link1 (rad) | " << v << " Link2 (rad) |";
  md << "\n|---|";
  for (std::size_t c = 0; c < 2 * AblationVariants().size(); ++c) md << "---|";
  md << "\n";
  bool any = false;
  for (const auto& [chain, label] : AblationChains()) {
    md << "| " << label << " |";
    for (const auto& v : AblationVariants()) {
      const RunResult* r = runs.Find(chain, "sine", v);
      any = any || r;
      if (!r)
        md << " | |";
      else if (r->diverged)
        md << " " << Diverged(*r) << " | |";
      else
        md << " " << Sci(r->rms_rad[0]) << " | " << Sci(r->rms_rad[1]) << " |";
    }
    md << "\n";
  }
  md << "\nNoise seed " << seed << "; each effect's parameters and their sources are in "
     << "`diagrams/measurement_chain.h`.\n\n";
  return any ? md.str() : "";
}

}  // namespace

std::string ResultTables(const Runs& runs, const std::vector<Job>& jobs, const std::string& sensors,
                         std::uint64_t seed, bool tuned) {
  std::string md;
  for (const PaperTable& table : PaperTables())
    md += PaperTableMarkdown(runs, sensors, tuned, table);
  md += ExtraTable(runs, jobs, sensors);
  if (sensors != "ideal") md += AblationTable(runs, seed);
  return md;
}

std::string SummaryCsv(const std::vector<Job>& jobs, const std::vector<RunResult>& results) {
  std::ostringstream summary;  // the runs of the tables only
  // Every row says how its run ended; the RMS of a run without samples is left empty.
  summary << "scenario,variant,rms_q1_rad,rms_q2_rad,paper_q1_rad,paper_q2_rad,wall_s,outcome,"
             "stop_time_s,stop_reason\n";
  summary.precision(17);
  const auto number = [&summary](double v) {
    if (std::isfinite(v)) summary << v;
  };
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    if (!jobs[k].main) continue;
    const RunResult& r = results[k];
    const auto paper = PaperRms(r.scenario, r.variant);
    summary << r.scenario << ',' << r.variant << ',';
    number(r.rms_rad[0]);
    summary << ',';
    number(r.rms_rad[1]);
    summary << ',';
    if (paper)
      summary << (*paper)[0] << ',' << (*paper)[1];
    else
      summary << ',';
    summary << ',' << r.wall_s << ',' << (r.diverged ? "diverged" : "completed") << ','
            << r.stop_time_s << ',' << CsvField(r.stop_reason) << '\n';
  }
  return summary.str();
}

std::string ReportMarkdown(const ReportSettings& s, const std::string& tables,
                           const std::vector<std::string>& figures) {
  std::ostringstream report;
  report << "# AF_DSMC on the simulated Scorbot: the paper's experiments\n\n"
         << "Settings: plant `" << s.plant << "`, sensors `" << s.sensors << "`"
         << (s.sensors == "ideal" ? "" : " (seed " + std::to_string(s.seed) + ")")
         << ", integrator `" << s.integrator << "` (" << s.integrator_detail << "), controller "
         << s.controller << ", sample period " << s.period_s << " s, pre-roll " << s.preroll_s
         << " s, " << s.runs << " runs on " << s.threads << " threads: " << OneDecimal(s.runs_s)
         << " s for the runs, their logs, figures and diagrams, " << OneDecimal(s.total_s)
         << " s in all. Ours: simulation; paper: experiment on the real arm.\n\n"
         << tables;
  for (const auto& f : figures) report << "![" << f << "](figures/" << f << ".png)\n\n";
  report << "Logs: `logs/SCENARIO_VARIANT.csv` (every " << s.log_every
         << "th sample of the 1 kHz controller"
         << (s.sensors == "ideal" ? "" : "; the comparison runs under logs/SENSORS/")
         << "); controller diagrams: `diagrams/VARIANT.svg`.\n";
  return report.str();
}

}  // namespace blocksim
