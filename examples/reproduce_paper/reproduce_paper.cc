// Reproduces the paper's experiments on the simulated Scorbot: every controller variant on
// every scenario, in parallel threads; prints Tables 3 and 4 beside the paper's, and writes
// summary.csv, report.md, per-run logs, figures (gnuplot) and the variant diagrams (Graphviz).
//   build/examples/reproduce_paper --out out --plant analytic
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>

#include "diagrams/experiment.h"
#include "examples/common/command_line.h"
#include "examples/reproduce_paper/paper_tables.h"
#include "multibody/kinematics.h"

namespace fs = std::filesystem;
using namespace blocksim;

namespace {

struct Settings {
  std::string out = "out";
  std::string only;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string integrator = "rk4";
  std::string plant = "simbody";
  int log_every = 10;  // write every 10th sample (100 Hz) to logs/; 1 writes all
  std::string sensors = "ideal";  // the measurement chain (diagrams/measurement_chain.h)
  std::uint64_t seed = 0;         // the sensor noise's
};

struct Job {
  const Scenario* scenario;
  Variant variant;
  std::string sensors;  // its measurement chain, a SensorOptions::ByName name
  bool main = true;     // a run of the tables; else a comparison (ideal, ablation) of them
  /// The run's name in logs/ and the figures: SCENARIO_VARIANT, under SENSORS/ for a comparison.
  std::string Name() const {
    const std::string run = scenario->name + "_" + VariantName(variant);
    return main ? run : sensors + "/" + run;
  }
};

// The effects of the measurement chain one at a time, then all of them: the ablation's rows.
const std::vector<std::pair<std::string, std::string>> kAblation = {
    {"ideal", "none (ideal)"},         {"encoders", "encoders"},
    {"velocity", "velocity estimate"}, {"current", "current noise and ADC"},
    {"delay", "one sample of delay"},  {"output", "DAC and amplifier"},
    {"realistic", "all (realistic)"},
};
const std::vector<std::string> kAblationVariants = {"AF_DSC", "AF_DSMC_DF"};

// The runs --only selects: "SCENARIO" or "SCENARIO,VARIANT"; empty selects all 20. With a
// measurement chain other than ideal, each is also run ideal (the tables show both), and the
// sine AF_DSC and AF_DSMC_DF runs with each effect alone and all together (the ablation).
std::vector<Job> SelectJobs(const std::string& only, const std::string& sensors) {
  std::vector<Job> jobs;
  std::string scenario_name = only, variant_name;
  if (const auto comma = only.find(','); comma != std::string::npos) {
    scenario_name = only.substr(0, comma);
    variant_name = only.substr(comma + 1);
  }
  const Scenario* picked = scenario_name.empty() ? nullptr : &ScenarioByName(scenario_name);
  const bool one_variant = !variant_name.empty();
  const Variant chosen = one_variant ? ParseVariant(variant_name) : Variant::kAfDsc;
  for (const Scenario& s : AllScenarios()) {
    if (picked && picked != &s) continue;
    for (Variant v : AllVariants()) {
      if (!one_variant || v == chosen) jobs.push_back({&s, v, sensors});
    }
  }
  if (sensors != "ideal") {
    auto has = [&](const Job& job) {
      return std::any_of(jobs.begin(), jobs.end(), [&](const Job& j) {
        return j.scenario == job.scenario && j.variant == job.variant && j.sensors == job.sensors;
      });
    };
    const std::size_t num_main = jobs.size();
    for (std::size_t k = 0; k < num_main; ++k) {
      std::vector<std::string> chains{"ideal"};
      const std::string variant = VariantName(jobs[k].variant);
      if (jobs[k].scenario->name == "sine" &&
          std::count(kAblationVariants.begin(), kAblationVariants.end(), variant)) {
        for (const auto& [chain, label] : kAblation) chains.push_back(chain);
      }
      for (const std::string& chain : chains) {
        const Job comparison{jobs[k].scenario, jobs[k].variant, chain, false};
        if (!has(comparison)) jobs.push_back(comparison);
      }
    }
  }
  // Longest runs first, so the threads finish together.
  std::stable_sort(jobs.begin(), jobs.end(),
                   [](const Job& a, const Job& b) { return a.scenario->duration_s > b.scenario->duration_s; });
  return jobs;
}

// A value that is not finite (the RMS of a run without samples is NaN) is left empty.
std::string Sci(double v) {
  if (!std::isfinite(v)) return "";
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", v);
  return text;
}
std::string Percent(double v) {
  if (!std::isfinite(v)) return "";
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", v);
  return text;
}

// A CSV field: quoted, with its quotes doubled, where it holds a comma, a quote or a line break.
std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// Writes `text` to `path` through a temporary file, so a failure leaves no half-written file.
void WriteText(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".part";
  {
    std::ofstream out(tmp);
    out << text;
    if (!out) throw std::runtime_error("cannot write '" + tmp.string() + "'");
  }
  fs::rename(tmp, path);
}

// The per-run log a reader opens: time, q, qd, error, V, current, Cartesian position (measured
// and reference), estimates, every `every`-th sample of the 1 kHz log.
Log ReportLog(const RunResult& r, const TwoLinkKinematics& kinematics, int every) {
  Log log;
  log.column_names = {"q1", "q2", "qd1", "qd2", "e1", "e2", "V1", "V2", "i1", "i2",
                      "x", "y", "xd", "yd", "chi1", "chi2", "Tf_hat1", "Tf_hat2"};
  for (const auto& name : r.estimates.column_names) log.column_names.push_back(name);
  log.column_names.push_back("W2_1_mean");
  log.column_names.push_back("W2_2_mean");
  const Log& t = r.tracking;
  auto col = [&](const char* name) { return t.ColumnIndex(name); };
  const int q1 = col("q1"), qd1 = col("qd1"), v1 = col("V1"), i1 = col("i1"), chi1 = col("chi1"),
            tf1 = col("Tf_hat1");
  for (std::size_t k = 0; k < t.num_samples(); k += every) {
    log.times.push_back(t.times[k]);
    const Eigen::Vector2d q(t.value(k, q1), t.value(k, q1 + 1)), qd(t.value(k, qd1), t.value(k, qd1 + 1));
    const Eigen::Vector2d x = kinematics.Forward(q), xd = kinematics.Forward(qd);
    for (double v : {q[0], q[1], qd[0], qd[1], q[0] - qd[0], q[1] - qd[1], t.value(k, v1),
                     t.value(k, v1 + 1), t.value(k, i1), t.value(k, i1 + 1), x[0], x[1], xd[0], xd[1],
                     t.value(k, chi1), t.value(k, chi1 + 1), t.value(k, tf1), t.value(k, tf1 + 1)}) {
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

// The finished runs, by measurement chain, scenario and variant.
class Runs {
 public:
  Runs(const std::vector<Job>& jobs, const std::vector<RunResult>& results) {
    for (std::size_t k = 0; k < jobs.size(); ++k)
      runs_[{jobs[k].sensors, jobs[k].scenario->name, VariantName(jobs[k].variant)}] = &results[k];
  }
  const RunResult* Find(const std::string& sensors, const std::string& scenario,
                        const std::string& variant) const {
    const auto found = runs_.find({sensors, scenario, variant});
    return found == runs_.end() ? nullptr : found->second;
  }

 private:
  std::map<std::tuple<std::string, std::string, std::string>, const RunResult*> runs_;
};

std::string Diverged(const RunResult& r) {
  char text[64];
  std::snprintf(text, sizeof text, "diverged at t = %.3f s", r.stop_time_s);
  return text;
}

// One of the paper's tables: our RMS and the paper's, each also in % of the reference row; with
// a measurement chain other than ideal, the ideal run's RMS beside it.
std::string PaperTable(const Runs& runs, const std::string& sensors, const std::string& title,
                       const std::vector<std::pair<std::string, std::string>>& rows,
                       const std::pair<std::string, std::string>& reference) {
  const RunResult* ref = runs.Find(sensors, reference.first, reference.second);
  const auto paper_ref = PaperRms(reference.first, reference.second);
  const bool beside_ideal = sensors != "ideal";
  std::ostringstream md;
  md << "### " << title << (beside_ideal ? ", sensors `" + sensors + "`" : "") << "\n\n"
     << "| Control system | Link1 (rad) | Link2 (rad) | Link1 (%) | Link2 (%) | "
     << (beside_ideal ? "ideal Link1 (rad) | ideal Link2 (rad) | " : "")
     << "paper Link1 (rad) | paper Link2 (rad) | paper Link1 (%) | paper Link2 (%) |\n"
     << (beside_ideal ? "|---|---|---|---|---|---|---|---|---|---|---|\n"
                      : "|---|---|---|---|---|---|---|---|---|\n");
  bool any = false;
  for (const auto& [scenario, variant] : rows) {
    const RunResult* r = runs.Find(sensors, scenario, variant);
    if (!r) continue;
    any = true;
    const auto paper = PaperRms(scenario, variant);
    const std::string label = variant + (scenario == "circle_dist" ? " (disturbance)" : "");
    md << "| " << label << (r->diverged ? " (" + Diverged(*r) + ")" : "");
    for (int j = 0; j < 2; ++j) md << " | " << Sci(r->rms_rad[j]);
    for (int j = 0; j < 2; ++j)
      md << " | "
         << (ref && ref->rms_rad[j] > 0 ? Percent(100 * r->rms_rad[j] / ref->rms_rad[j]) : "");
    if (beside_ideal) {
      const RunResult* ideal = runs.Find("ideal", scenario, variant);
      for (int j = 0; j < 2; ++j) md << " | " << (ideal ? Sci(ideal->rms_rad[j]) : "");
    }
    for (int j = 0; j < 2; ++j) md << " | " << (paper ? Sci((*paper)[j]) : "");
    for (int j = 0; j < 2; ++j) md << " | " << (paper && paper_ref ? Percent(100 * (*paper)[j] / (*paper_ref)[j]) : "");
    md << " |\n";
  }
  md << "\n% columns are relative to " << reference.second << " on " << reference.first
     << (beside_ideal ? " with the same sensors" : "") << ".";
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
    const RunResult& r = *runs.Find(job.sensors, job.scenario->name, variant);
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
  for (const auto& v : kAblationVariants)
    md << " " << v << " Link1 (rad) | " << v << " Link2 (rad) |";
  md << "\n|---|";
  for (std::size_t c = 0; c < 2 * kAblationVariants.size(); ++c) md << "---|";
  md << "\n";
  bool any = false;
  for (const auto& [chain, label] : kAblation) {
    md << "| " << label << " |";
    for (const auto& v : kAblationVariants) {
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

// A gnuplot figure: panels of (title, y label, curves); a curve is (run, x column, y column, label).
struct Curve {
  std::string run, x, y, label;
  double scale = 1;  // plots y / scale
};
struct Panel {
  std::string title, xlabel, ylabel;
  std::vector<Curve> curves;
  bool equal_axes = false;
};

// A figure of panels, drawn once every run its curves read has finished.
struct Figure {
  std::string name, title;
  std::vector<Panel> panels;
  int columns;
  double clip = 0;  // > 0: the pre-roll is plotted, and |y| > clip is left out (a diverging run)
};

// The report logs of the runs, by run name ("sine_AF_DSC").
using RunLogs = std::map<std::string, const Log*>;

fs::path FigurePng(const fs::path& out, const Figure& figure) { return out / "figures" / (figure.name + ".png"); }
fs::path FigureScript(const fs::path& out, const Figure& figure) { return out / "figures" / (figure.name + ".gp"); }

// Writes the figure's data and gnuplot script; returns the script's path. The data
// (`figures/NAME.csv`) holds exactly what the figure plots: t >= 0 only (the pre-roll is not
// part of the experiment; a figure that clips shows it), one column per run and quantity,
// already divided by the curve's scale, so gnuplot reads a narrow file and evaluates no
// expression.
fs::path WriteFigure(const fs::path& out, const RunLogs& logs, const Figure& figure) {
  const std::string& name = figure.name;
  const std::vector<Panel>& panels = figure.panels;
  const int columns = figure.columns;
  Log data;
  std::map<std::string, int> column_of;  // "run.quantity[/scale]" -> gnuplot column (1 is t)
  std::vector<std::pair<const Log*, int>> sources;  // per data column: log and its column
  std::vector<double> scales;
  auto column = [&](const std::string& run, const std::string& quantity, double scale) {
    if (quantity == "t") return 1;
    std::string key = run + "." + quantity;
    if (scale != 1) key += "/" + Sci(scale);
    const auto found = column_of.find(key);
    if (found != column_of.end()) return found->second;
    const Log* log = logs.at(run);
    sources.emplace_back(log, log->ColumnIndex(quantity));
    scales.push_back(scale);
    data.column_names.push_back(key);
    return column_of[key] = static_cast<int>(data.column_names.size()) + 1;
  };
  std::ostringstream plots;
  for (const Panel& p : panels) {
    plots << "set title '" << p.title << "'\nset xlabel '" << p.xlabel << "'\nset ylabel '" << p.ylabel << "'\n"
          << (p.equal_axes ? "set size ratio -1\n" : "set size noratio\n") << "plot ";
    for (std::size_t c = 0; c < p.curves.size(); ++c) {
      const Curve& curve = p.curves[c];
      plots << (c ? ", " : "") << "'" << (out / "figures" / (name + ".csv")).string() << "' using "
            << column(curve.run, curve.x, 1) << ":" << column(curve.run, curve.y, curve.scale)
            << " with lines lw 1.2 title '" << curve.label << "'";
    }
    plots << "\n";
  }
  // Rows: the longest run's samples at t >= 0; a run that stopped earlier has NaN there.
  const Log* longest = sources.front().first;
  for (const auto& [log, col] : sources)
    if (log->num_samples() > longest->num_samples()) longest = log;
  const auto first = [](const Log& log) {
    return static_cast<std::size_t>(std::lower_bound(log.times.begin(), log.times.end(), 0.0) - log.times.begin());
  };
  for (std::size_t k = figure.clip > 0 ? 0 : first(*longest); k < longest->num_samples(); ++k) {
    data.times.push_back(longest->times[k]);
    for (std::size_t s = 0; s < sources.size(); ++s) {
      const Log& log = *sources[s].first;
      const double y = k < log.num_samples() ? log.value(k, sources[s].second) / scales[s] : NAN;
      data.values.push_back(figure.clip > 0 && !(std::abs(y) <= figure.clip) ? NAN : y);
    }
  }
  WriteCsv((out / "figures" / (name + ".csv")).string(), {&data});

  const fs::path script = FigureScript(out, figure);
  const int rows = (static_cast<int>(panels.size()) + columns - 1) / columns;
  std::ostringstream gp;
  gp << "set terminal pngcairo size " << 560 * columns << "," << 380 * rows << " font 'Sans,9'\n"
     << "set output '" << FigurePng(out, figure).string() << "'\n"
     << "set datafile separator comma\nset datafile columnheaders\nset termoption noenhanced\n"
     << "set grid\nset key top right\nset format y \"%.7g\"\n"
     << "set multiplot layout " << rows << "," << columns << " title '" << figure.title << "'\n"
     << plots.str() << "unset multiplot\n";
  WriteText(script, gp.str());
  return script;
}

bool HaveCommand(const std::string& name) {
  return std::system(("command -v " + name + " >/dev/null 2>&1").c_str()) == 0;
}

// One gnuplot process draws every figure, each as soon as its data is written: starting gnuplot
// (cairo, fonts) costs as much as drawing a figure. A figure is drawn when its PNG exists once
// gnuplot has finished: gnuplot removes the PNG of a script that fails (and goes on with the
// next).
class FigurePipe {
 public:
  FigurePipe() {
    if (!HaveCommand("gnuplot")) return;
    std::signal(SIGPIPE, SIG_IGN);  // a gnuplot that dies makes writes fail, not the program
    pipe_ = popen("gnuplot 2>/dev/null", "w");
  }
  FigurePipe(const FigurePipe&) = delete;
  FigurePipe& operator=(const FigurePipe&) = delete;
  ~FigurePipe() { Finish(); }

  /// Queues `script`, which writes `png`; any older `png` is removed first.
  void Draw(const fs::path& script, const fs::path& png) {
    std::lock_guard<std::mutex> lock(mutex_);
    fs::remove(png);
    if (pipe_ == nullptr) return;
    // Each script sets its own terminal and output; reset clears what a script leaves set, and
    // `unset multiplot` ends the multiplot of a script that failed inside it (else the next
    // script could not set its output).
    std::fprintf(pipe_,
                 "reset errors\nload '%s'\nfailed = GPVAL_ERRNO\nunset multiplot\nunset output\n"
                 "if (failed != 0) { system \"rm -f '%s'\" }\nreset\n",
                 script.c_str(), png.c_str());
    std::fflush(pipe_);
  }
  /// Waits for gnuplot to draw everything queued.
  void Finish() {
    if (pipe_ != nullptr) pclose(pipe_);
    pipe_ = nullptr;
  }

 private:
  std::mutex mutex_;
  FILE* pipe_ = nullptr;
};

// The controller diagrams, laid out by one dot process: its start costs more than a layout.
struct Diagrams {
  std::vector<fs::path> dots;  // dot writes X.dot.svg beside each X.dot
  std::string command;         // empty without Graphviz
  static fs::path Svg(const fs::path& dot) { return fs::path(dot).replace_extension(".svg"); }
};

// The figures whose runs are all among `jobs`.
std::vector<Figure> PlanFigures(const std::vector<Job>& jobs) {
  auto have = [&](const std::string& s, const std::vector<std::string>& variants) {
    for (const auto& v : variants) {
      const auto is_run = [&](const Job& j) {
        return j.main && j.scenario->name == s && VariantName(j.variant) == v;
      };
      if (std::none_of(jobs.begin(), jobs.end(), is_run)) return false;
    }
    return true;
  };
  auto errors = [](const std::string& scenario, const std::vector<std::string>& variants, int joint) {
    Panel p{"tracking error, link " + std::to_string(joint), "t [s]", "q - qd [rad]", {}};
    for (const auto& v : variants) p.curves.push_back({scenario + "_" + v, "t", "e" + std::to_string(joint), v});
    return p;
  };
  auto inputs = [](const std::string& scenario, const std::vector<std::string>& variants, int joint) {
    Panel p{"control input u_d, link " + std::to_string(joint), "t [s]", "V [V]", {}};
    for (const auto& v : variants) p.curves.push_back({scenario + "_" + v, "t", "V" + std::to_string(joint), v});
    return p;
  };
  auto plane = [](const std::string& scenario, const std::vector<std::string>& variants) {
    Panel p{"end effector in the x-y plane", "x [m]", "y [m]", {}, true};
    p.curves.push_back({scenario + "_" + variants.front(), "xd", "yd", "reference"});
    for (const auto& v : variants) p.curves.push_back({scenario + "_" + v, "x", "y", v});
    return p;
  };
  std::vector<Figure> drawn;
  auto draw = [&](const std::string& name, const std::string& title,
                  const std::vector<Panel>& panels, int cols, double clip = 0) {
    drawn.push_back({name, title, panels, cols, clip});
  };
  const std::vector<std::string> fig3{"AF_DSC", "AF_DSMC"};
  if (have("sine", fig3)) {
    draw("fig3_sine_dsc_vs_dsmc", "Fig. 3: sine command, AF_DSC and AF_DSMC",
         {errors("sine", fig3, 1), errors("sine", fig3, 2), inputs("sine", fig3, 1), inputs("sine", fig3, 2)}, 2);
  }
  const std::vector<std::string> fig4{"AF_DSMC", "AF_DSMC_D", "AF_DSMC_DF"};
  if (have("sine", fig4)) {
    draw("fig4_sine_compensation", "Fig. 4: sine command, deadzone and friction compensation",
         {errors("sine", fig4, 1), errors("sine", fig4, 2)}, 2);
  }
  if (have("sine", {"AF_DSMC_DF"})) {
    const std::string run = "sine_AF_DSMC_DF";
    const FrictionParams f = FrictionParams::Paper();
    draw("fig5_sine_estimates", "Fig. 5: estimates of AF_DSMC_DF, sine command",
         {Panel{"fuzzy weights W2 (mean over the 49 rules)", "t [s]", "W2 [rad/s^2]",
                {{run, "t", "W2_1_mean", "joint 1"}, {run, "t", "W2_2_mean", "joint 2"}}},
          Panel{"uncertainty bound rho3 (bias estimate)", "t [s]", "[rad/s^2]",
                {{run, "t", "rho31", "joint 1"}, {run, "t", "rho32", "joint 2"}}},
          Panel{"friction parameters, joint 1 (estimate / Table 1 value)", "t [s]", "",
                {{run, "t", "sigma01", "sigma0", f.sigma0[0]}, {run, "t", "sigma11", "sigma1", f.sigma1[0]},
                 {run, "t", "sigma21", "sigma2", f.sigma2[0]}, {run, "t", "theta1", "theta", f.theta[0]}}},
          Panel{"estimated friction torque", "t [s]", "[Nm]",
                {{run, "t", "Tf_hat1", "joint 1"}, {run, "t", "Tf_hat2", "joint 2"}}},
          Panel{"deadzone breakpoints", "t [s]", "[Nm]",
                {{run, "t", "B_right1", "B_r 1"}, {run, "t", "B_right2", "B_r 2"},
                 {run, "t", "B_left1", "B_l 1"}, {run, "t", "B_left2", "B_l 2"}}},
          Panel{"deadzone slopes", "t [s]", "",
                {{run, "t", "m_right1", "m_r 1"}, {run, "t", "m_right2", "m_r 2"},
                 {run, "t", "m_left1", "m_l 1"}, {run, "t", "m_left2", "m_l 2"}}}},
         2);
  }
  if (have("circle", fig4)) {
    draw("fig6_circle", "Fig. 6: circle command",
         {plane("circle", fig4), errors("circle", fig4, 1), errors("circle", fig4, 2)}, 3);
  }
  const std::vector<std::string> fig7{"AF_DSC_DF", "AF_DSMC_DF"};
  if (have("circle_dist", fig7)) {
    draw("fig7_circle_disturbance", "Fig. 7: circle command with 1.8 kg payload and voltage pulses",
         {plane("circle_dist", fig7), errors("circle_dist", fig7, 1), errors("circle_dist", fig7, 2)}, 3);
  }
  const std::vector<std::string> all{"AF_DSC", "AF_DSMC", "AF_DSMC_D", "AF_DSMC_DF", "AF_DSC_DF"};
  if (have("sine_nograv", all)) {
    draw("extra_sine_nograv", "sine without gravity: where deadzone compensation shows",
         {errors("sine_nograv", all, 1), errors("sine_nograv", all, 2)}, 2);
  }
  // With a measurement chain: the sine's errors beside the ideal run's, per variant and link,
  // from the start of the pre-roll (a run may diverge there); errors beyond the command's
  // amplitude are left out, so that a diverging run does not set the scale.
  const std::string sensors = jobs.front().sensors;
  if (sensors != "ideal" && have("sine", kAblationVariants)) {
    std::vector<Panel> panels;
    for (const auto& v : kAblationVariants) {
      for (int joint = 1; joint <= 2; ++joint) {
        const std::string e = "e" + std::to_string(joint);
        panels.push_back(
            {v + ": tracking error, link " + std::to_string(joint),
             "t [s]",
             "q - qd [rad]",
             {{"sine_" + v, "t", e, "sensors " + sensors}, {"ideal/sine_" + v, "t", e, "ideal"}}});
      }
    }
    draw("sine_ideal_vs_sensors", "sine command: ideal measurements against sensors " + sensors,
         panels, 2, 0.005);
  }
  return drawn;
}

Diagrams PlanDiagrams(const fs::path& out, const ControllerParams& params) {
  Diagrams diagrams;
  for (Variant v : AllVariants()) {
    const fs::path dot = out / "diagrams" / (VariantName(v) + ".dot");
    WriteText(dot, MakeController(v, params)->GetGraphvizString());
    fs::remove(Diagrams::Svg(dot));
    diagrams.dots.push_back(dot);
  }
  // SVG: scalable, its text searchable, and half the time of a PNG (no rasterising).
  if (HaveCommand("dot")) {
    diagrams.command = "dot -Tsvg -O";
    for (const fs::path& dot : diagrams.dots) diagrams.command += " '" + dot.string() + "'";
  }
  return diagrams;
}

void DrawDiagrams(const Diagrams& diagrams) {
  if (diagrams.command.empty()) return;
  (void)std::system((diagrams.command + " 2>/dev/null").c_str());
  for (const fs::path& dot : diagrams.dots) {
    std::error_code ignored;  // a diagram dot did not write is reported missing by the caller
    fs::rename(dot.string() + ".svg", Diagrams::Svg(dot), ignored);
  }
}

}  // namespace

int main(int argc, char** argv) {
  Settings settings;
  // RK45's defaults here: the loosest tolerance bench/integrator_study found to keep the paper
  // runs' RMS errors where the README says (AF_DSC within 1e-3 of RK4 at 10 kHz).
  double options_rtol = 1e-6, options_atol = 1e-12;
  CLI::App app("Reproduces the paper's Tables 3 and 4 and Figures 3-7 on the simulated Scorbot");
  app.add_option("--out", settings.out, "output folder")->capture_default_str();
  app.add_option("--only", settings.only, "SCENARIO or SCENARIO,VARIANT (default: all 20 runs)");
  app.add_option("--jobs", settings.jobs, "parallel runs (default: number of cores)")->capture_default_str();
  app.add_option("--integrator", settings.integrator, "rk4 | rk45")->capture_default_str();
  app.add_option("--plant", settings.plant, "simbody | analytic")->capture_default_str();
  app.add_option("--rtol", options_rtol, "RK45 relative tolerance")
      ->check(cli::kPositive)
      ->capture_default_str();
  app.add_option("--atol", options_atol, "RK45 absolute tolerance")
      ->check(cli::kPositive)
      ->capture_default_str();
  app.add_option("--log-every", settings.log_every, "write every Nth 1 kHz sample to logs/")->capture_default_str();
  app.add_option(
         "--sensors", settings.sensors,
         "ideal (CONTROL.md: q, qdot, i exact) | realistic (encoders, velocity estimate, noisy "
         "current ADC, one sample of delay, DAC and amplifier) | a list of those effects: "
         "encoders,velocity,current,delay,output")
      ->capture_default_str();
  app.add_option("--seed", settings.seed, "seed of the sensor noise (0 to 2^64 - 1)")
      ->check(cli::kUnsigned)
      ->capture_default_str();
  if (const auto exit_code = ParseCommandLine(app, argc, argv)) return *exit_code;

  std::vector<Job> jobs;
  ExperimentOptions options;
  try {  // every argument is checked before anything is written
    if (settings.jobs < 1) throw std::invalid_argument("--jobs " + std::to_string(settings.jobs) + ": must be >= 1");
    if (settings.log_every < 1) throw std::invalid_argument("--log-every " + std::to_string(settings.log_every) + ": must be >= 1");
    jobs = SelectJobs(settings.only, settings.sensors);
    options.backend = ParseArmBackend(settings.plant);
    options.sensors = SensorOptions::ByName(settings.sensors);
    options.random_seed = settings.seed;
    options.simulator.scheme = ParseIntegrationScheme(settings.integrator);
    options.estimates_log_period_s = settings.log_every * options.controller.period_s;
    options.w2_log_period_s = options.estimates_log_period_s;
    options.simulator.rk45.rtol = options_rtol;
    options.simulator.rk45.atol = options_atol;
    Rk45Integrator check(options.simulator.rk45);  // rejects a non-positive tolerance now
    const fs::path out(settings.out);
    for (const char* sub : {"logs", "figures", "diagrams"}) fs::create_directories(out / sub);
    for (const Job& job : jobs) fs::create_directories((out / "logs" / job.Name()).parent_path());
  } catch (const fs::filesystem_error& e) {
    std::cerr << "error: cannot create output folder '" << settings.out << "': " << e.code().message() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  const fs::path out(settings.out);

  const auto start = std::chrono::steady_clock::now();
  const ArmModel& arm = options.plant.arm;
  const TwoLinkKinematics kinematics(arm.links[0].length_m, arm.links[1].length_m);
  std::vector<RunResult> results(jobs.size());
  std::vector<std::string> errors(jobs.size());
  std::vector<Log> report_logs(jobs.size());  // what logs/ holds, kept for the figures
  // The controller diagrams do not depend on the runs: the first thread without a run left
  // draws them while the others finish theirs.
  Diagrams diagrams;
  try {
    diagrams = PlanDiagrams(out, options.controller);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  // The thread that finishes the last run of a figure writes its data and queues it to gnuplot,
  // which draws it while the threads go on with their runs.
  const std::vector<Figure> figures = PlanFigures(jobs);
  RunLogs logs;
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    logs[jobs[k].Name()] = &report_logs[k];
  }
  std::vector<std::vector<std::size_t>> figures_of_run(jobs.size());
  std::vector<std::atomic<int>> runs_left(figures.size());
  for (std::size_t f = 0; f < figures.size(); ++f) {
    std::set<std::string> runs;
    for (const Panel& p : figures[f].panels)
      for (const Curve& c : p.curves) runs.insert(c.run);
    for (std::size_t k = 0; k < jobs.size(); ++k) {
      if (runs.count(jobs[k].Name())) figures_of_run[k].push_back(f);
    }
    runs_left[f] = static_cast<int>(runs.size());
  }
  FigurePipe gnuplot;
  auto draw_figure = [&](std::size_t f) {
    gnuplot.Draw(WriteFigure(out, logs, figures[f]), FigurePng(out, figures[f]));
  };
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> diagrams_started{false};
  std::mutex print;
  auto worker = [&] {
    for (std::size_t k = next++; k < jobs.size(); k = next++) {
      try {
        ExperimentOptions job_options = options;
        job_options.sensors = SensorOptions::ByName(jobs[k].sensors);
        results[k] = RunExperiment(*jobs[k].scenario, jobs[k].variant, job_options);
        const RunResult& r = results[k];
        report_logs[k] = ReportLog(r, kinematics, settings.log_every);
        WriteCsv((out / "logs" / (jobs[k].Name() + ".csv")).string(), {&report_logs[k]});
        std::lock_guard<std::mutex> lock(print);
        const std::string chain = jobs[k].main ? "" : " (" + jobs[k].sensors + ")";
        std::fprintf(stderr,
                     "[%2zu/%zu] %-11s %-10s%s simulated %5.1f s in %6.2f s wall, %lld derivative "
                     "evaluations%s\n",
                     ++done, jobs.size(), r.scenario.c_str(), r.variant.c_str(), chain.c_str(),
                     r.stop_time_s + options.preroll_s, r.wall_s,
                     static_cast<long long>(r.integrator.derivative_evaluations),
                     r.diverged ? (" - " + r.stop_reason).c_str() : "");
      } catch (const std::exception& e) {
        errors[k] = e.what();
        continue;
      }
      try {
        for (std::size_t f : figures_of_run[k]) {
          if (--runs_left[f] == 0) draw_figure(f);
        }
      } catch (const std::exception& e) {
        errors[k] = e.what();
      }
    }
    if (!diagrams_started.exchange(true)) DrawDiagrams(diagrams);
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < std::min<int>(settings.jobs, static_cast<int>(jobs.size())); ++t) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  gnuplot.Finish();
  const double runs_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const std::string& e : errors) {
    if (e.empty()) continue;
    std::cerr << "error: " << e << "\n";
    return 2;
  }

  const Runs runs(jobs, results);
  try {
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
      if (paper) summary << (*paper)[0] << ',' << (*paper)[1];
      else summary << ',';
      summary << ',' << r.wall_s << ',' << (r.diverged ? "diverged" : "completed") << ','
              << r.stop_time_s << ',' << CsvField(r.stop_reason) << '\n';
    }
    WriteText(out / "summary.csv", summary.str());
    std::vector<std::string> drawn_figures;
    for (const Figure& figure : figures) {
      if (fs::exists(FigurePng(out, figure))) drawn_figures.push_back(figure.name);
      else std::cerr << "warning: could not draw " << figure.name << " (gnuplot '" << FigureScript(out, figure).string() << "')\n";
    }
    for (const fs::path& dot : diagrams.dots) {
      const std::string svg = Diagrams::Svg(dot).string();
      if (!fs::exists(svg)) {
        std::cerr << "warning: could not draw " << svg << " (dot -Tsvg '" << dot.string() << "' -o '" << svg << "')\n";
      }
    }

    const std::string table3 = PaperTable(
        runs, settings.sensors, "Table 3: RMS tracking error, sine command",
        {{"sine", "AF_DSC"}, {"sine", "AF_DSMC"}, {"sine", "AF_DSMC_D"}, {"sine", "AF_DSMC_DF"}},
        {"sine", "AF_DSC"});
    const std::string table4 =
        PaperTable(runs, settings.sensors, "Table 4: RMS tracking error, circle command",
                   {{"circle", "AF_DSMC"},
                    {"circle", "AF_DSMC_D"},
                    {"circle", "AF_DSMC_DF"},
                    {"circle_dist", "AF_DSC_DF"},
                    {"circle_dist", "AF_DSMC_DF"}},
                   {"circle", "AF_DSMC"});
    const std::string extra =
        ExtraTable(runs, jobs, settings.sensors) +
        (settings.sensors == "ideal" ? "" : AblationTable(runs, settings.seed));
    const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    std::ostringstream report;
    std::ostringstream integrator;
    if (options.simulator.scheme == IntegrationScheme::kRk45) {
      integrator << "rtol " << options.simulator.rk45.rtol << ", atol " << options.simulator.rk45.atol;
    } else {
      integrator << "step " << options.simulator.rk4_step_s << " s";
    }
    report << "# AF_DSMC on the simulated Scorbot: the paper's experiments\n\n"
           << "Settings: plant `" << settings.plant << "`, sensors `" << settings.sensors << "`"
           << (settings.sensors == "ideal" ? "" : " (seed " + std::to_string(settings.seed) + ")")
           << ", integrator `" << settings.integrator << "` (" << integrator.str()
           << "), controller `ControllerParams::Paper()` "
           << "(CONTROL.md 4.10), sample period " << options.controller.period_s << " s, pre-roll "
           << options.preroll_s << " s, " << results.size() << " runs on " << settings.jobs
           << " threads: " << Percent(runs_s)
           << " s for the runs, their logs, figures and diagrams, " << Percent(total_s)
           << " s in all. Ours: simulation; paper: experiment on the real arm.\n\n"
           << table3 << table4 << extra;
    for (const auto& f : drawn_figures) report << "![" << f << "](figures/" << f << ".png)\n\n";
    report << "Logs: `logs/SCENARIO_VARIANT.csv` (every " << settings.log_every
           << "th sample of the 1 kHz controller"
           << (settings.sensors == "ideal" ? "" : "; the comparison runs under logs/SENSORS/")
           << "); controller diagrams: `diagrams/VARIANT.svg`.\n";
    WriteText(out / "report.md", report.str());

    std::cout << table3 << table4 << extra;
    std::printf("%zu runs: %.1f s for the runs, their logs, figures and diagrams, %.1f s in all; wrote %s/report.md, summary.csv, %zu figures\n",
                results.size(), runs_s, total_s, settings.out.c_str(), drawn_figures.size());
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  // The tables' runs set the exit code: a comparison run that diverges is a finding.
  for (std::size_t k = 0; k < jobs.size(); ++k)
    if (jobs[k].main && results[k].diverged) return 1;
  return 0;
}
