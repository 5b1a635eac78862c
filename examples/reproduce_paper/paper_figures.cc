#include "examples/reproduce_paper/paper_figures.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "examples/common/text_output.h"

namespace fs = std::filesystem;

namespace blocksim {

fs::path Figure::Png(const fs::path& out) const { return out / "figures" / (name + ".png"); }
fs::path Figure::Script(const fs::path& out) const { return out / "figures" / (name + ".gp"); }

std::vector<std::string> Figure::Runs() const {
  std::set<std::string> runs;
  for (const Panel& p : panels)
    for (const Curve& c : p.curves) runs.insert(c.run);
  return {runs.begin(), runs.end()};
}

namespace {

Panel Errors(const std::string& scenario, const std::vector<std::string>& variants, int joint) {
  Panel p{"tracking error, link " + std::to_string(joint), "t [s]", "q - qd [rad]", {}};
  for (const auto& v : variants)
    p.curves.push_back({scenario + "_" + v, "t", "e" + std::to_string(joint), v});
  return p;
}

Panel Inputs(const std::string& scenario, const std::vector<std::string>& variants, int joint) {
  Panel p{"control input u_d, link " + std::to_string(joint), "t [s]", "V [V]", {}};
  for (const auto& v : variants)
    p.curves.push_back({scenario + "_" + v, "t", "V" + std::to_string(joint), v});
  return p;
}

Panel Plane(const std::string& scenario, const std::vector<std::string>& variants) {
  Panel p{"end effector in the x-y plane", "x [m]", "y [m]", {}, true};
  p.curves.push_back({scenario + "_" + variants.front(), "xd", "yd", "reference"});
  for (const auto& v : variants) p.curves.push_back({scenario + "_" + v, "x", "y", v});
  return p;
}

// Fig. 5: the estimates of AF_DSMC_DF on the sine.
Figure EstimatesFigure(const FrictionParams& f) {
  const std::string run = "sine_AF_DSMC_DF";
  return {"fig5_sine_estimates",
          "Fig. 5: estimates of AF_DSMC_DF, sine command",
          {Panel{"fuzzy weights W2 (mean over the 49 rules)",
                 "t [s]",
                 "W2 [rad/s^2]",
                 {{run, "t", "W2_1_mean", "joint 1"}, {run, "t", "W2_2_mean", "joint 2"}}},
           Panel{"uncertainty bound rho3 (bias estimate)",
                 "t [s]",
                 "[rad/s^2]",
                 {{run, "t", "rho31", "joint 1"}, {run, "t", "rho32", "joint 2"}}},
           Panel{"friction parameters, joint 1 (estimate / Table 1 value)",
                 "t [s]",
                 "",
                 {{run, "t", "sigma01", "sigma0", f.sigma0[0]},
                  {run, "t", "sigma11", "sigma1", f.sigma1[0]},
                  {run, "t", "sigma21", "sigma2", f.sigma2[0]},
                  {run, "t", "theta1", "theta", f.theta[0]}}},
           Panel{"estimated friction torque",
                 "t [s]",
                 "[Nm]",
                 {{run, "t", "Tf_hat1", "joint 1"}, {run, "t", "Tf_hat2", "joint 2"}}},
           Panel{"deadzone breakpoints",
                 "t [s]",
                 "[Nm]",
                 {{run, "t", "B_right1", "B_r 1"},
                  {run, "t", "B_right2", "B_r 2"},
                  {run, "t", "B_left1", "B_l 1"},
                  {run, "t", "B_left2", "B_l 2"}}},
           Panel{"deadzone slopes",
                 "t [s]",
                 "",
                 {{run, "t", "m_right1", "m_r 1"},
                  {run, "t", "m_right2", "m_r 2"},
                  {run, "t", "m_left1", "m_l 1"},
                  {run, "t", "m_left2", "m_l 2"}}}},
          2};
}

// With a measurement chain: the sine's errors beside the ideal run's, per variant and link, from
// the start of the pre-roll (a run may diverge there); errors beyond the command's amplitude
// are left out, so that a diverging run does not set the scale.
Figure SensorsFigure(const std::string& sensors) {
  std::vector<Panel> panels;
  for (const auto& v : AblationVariants()) {
    for (int joint = 1; joint <= 2; ++joint) {
      const std::string e = "e" + std::to_string(joint);
      panels.push_back(
          {v + ": tracking error, link " + std::to_string(joint),
           "t [s]",
           "q - qd [rad]",
           {{"sine_" + v, "t", e, "sensors " + sensors}, {"ideal/sine_" + v, "t", e, "ideal"}}});
    }
  }
  return {"sine_ideal_vs_sensors", "sine command: ideal measurements against sensors " + sensors,
          panels, 2, 0.005};
}

}  // namespace

std::vector<Figure> PlanFigures(const std::vector<Job>& jobs,
                                const FrictionParams& nominal_friction) {
  const std::vector<std::string> fig3{"AF_DSC", "AF_DSMC"},
      fig4{"AF_DSMC", "AF_DSMC_D", "AF_DSMC_DF"}, fig7{"AF_DSC_DF", "AF_DSMC_DF"};
  std::vector<std::string> all;
  for (Variant v : AllVariants()) all.push_back(VariantName(v));
  const std::vector<Figure> candidates = {
      {"fig3_sine_dsc_vs_dsmc",
       "Fig. 3: sine command, AF_DSC and AF_DSMC",
       {Errors("sine", fig3, 1), Errors("sine", fig3, 2), Inputs("sine", fig3, 1),
        Inputs("sine", fig3, 2)},
       2},
      {"fig4_sine_compensation",
       "Fig. 4: sine command, deadzone and friction compensation",
       {Errors("sine", fig4, 1), Errors("sine", fig4, 2)},
       2},
      EstimatesFigure(nominal_friction),
      {"fig6_circle",
       "Fig. 6: circle command",
       {Plane("circle", fig4), Errors("circle", fig4, 1), Errors("circle", fig4, 2)},
       3},
      {"fig7_circle_disturbance",
       "Fig. 7: circle command with 1.8 kg payload and voltage pulses",
       {Plane("circle_dist", fig7), Errors("circle_dist", fig7, 1), Errors("circle_dist", fig7, 2)},
       3},
      {"extra_sine_nograv",
       "sine without gravity: where deadzone compensation shows",
       {Errors("sine_nograv", all, 1), Errors("sine_nograv", all, 2)},
       2},
  };
  std::set<std::string> made;  // the runs of the tables among the jobs
  for (const Job& j : jobs)
    if (j.main) made.insert(j.Name());
  auto drawable = [&](const Figure& f) {
    for (const std::string& run : f.Runs())
      if (!made.count(run)) return false;
    return true;
  };
  std::vector<Figure> drawn;
  for (const Figure& f : candidates)
    if (drawable(f)) drawn.push_back(f);
  const std::string sensors = jobs.front().sensors;
  if (sensors != "ideal") {
    Figure f = SensorsFigure(sensors);
    made.clear();
    for (const Job& j : jobs) made.insert(j.Name());
    if (drawable(f)) drawn.push_back(f);
  }
  return drawn;
}

namespace {

// The figure's data: one column per run and quantity, already divided by the curve's scale, so
// gnuplot reads a narrow file and evaluates no expression.
class FigureData {
 public:
  explicit FigureData(const RunLogs& logs) : logs_(logs) {}

  /// The gnuplot column of `quantity` of `run` (1 is t).
  int Column(const std::string& run, const std::string& quantity, double scale) {
    if (quantity == "t") return 1;
    std::string key = run + "." + quantity;
    if (scale != 1) key += "/" + Sci(scale);
    const auto found = column_of_.find(key);
    if (found != column_of_.end()) return found->second;
    const Log* log = logs_.at(run);
    sources_.emplace_back(log, log->ColumnIndex(quantity));
    scales_.push_back(scale);
    data_.column_names.push_back(key);
    return column_of_[key] = static_cast<int>(data_.column_names.size()) + 1;
  }

  /// Rows: the longest run's samples (at t >= 0 unless `clip` > 0); a run that stopped earlier
  /// has NaN there, and so has |y| > clip.
  const Log& Rows(double clip) {
    const Log* longest = sources_.front().first;
    for (const auto& [log, col] : sources_)
      if (log->num_samples() > longest->num_samples()) longest = log;
    const auto first = static_cast<std::size_t>(
        std::lower_bound(longest->times.begin(), longest->times.end(), 0.0) -
        longest->times.begin());
    for (std::size_t k = clip > 0 ? 0 : first; k < longest->num_samples(); ++k) {
      data_.times.push_back(longest->times[k]);
      for (std::size_t s = 0; s < sources_.size(); ++s) {
        const Log& log = *sources_[s].first;
        const double y =
            k < log.num_samples() ? log.value(k, sources_[s].second) / scales_[s] : NAN;
        data_.values.push_back(clip > 0 && !(std::abs(y) <= clip) ? NAN : y);
      }
    }
    return data_;
  }

 private:
  const RunLogs& logs_;
  Log data_;
  std::map<std::string, int> column_of_;             // "run.quantity[/scale]" -> gnuplot column
  std::vector<std::pair<const Log*, int>> sources_;  // per data column: log and its column
  std::vector<double> scales_;
};

}  // namespace

fs::path WriteFigure(const fs::path& out, const RunLogs& logs, const Figure& figure) {
  FigureData data(logs);
  const fs::path csv = out / "figures" / (figure.name + ".csv");
  std::ostringstream plots;
  for (const Panel& p : figure.panels) {
    plots << "set title '" << p.title << "'\nset xlabel '" << p.xlabel << "'\nset ylabel '"
          << p.ylabel << "'\n"
          << (p.equal_axes ? "set size ratio -1\n" : "set size noratio\n") << "plot ";
    for (std::size_t c = 0; c < p.curves.size(); ++c) {
      const Curve& curve = p.curves[c];
      plots << (c ? ", " : "") << "'" << csv.string() << "' using "
            << data.Column(curve.run, curve.x, 1) << ":"
            << data.Column(curve.run, curve.y, curve.scale) << " with lines lw 1.2 title '"
            << curve.label << "'";
    }
    plots << "\n";
  }
  WriteCsv(csv.string(), {&data.Rows(figure.clip)});

  const int rows = (static_cast<int>(figure.panels.size()) + figure.columns - 1) / figure.columns;
  std::ostringstream gp;
  gp << "set terminal pngcairo size " << 560 * figure.columns << "," << 380 * rows
     << " font 'Sans,9'\n"
     << "set output '" << figure.Png(out).string() << "'\n"
     << "set datafile separator comma\nset datafile columnheaders\nset termoption noenhanced\n"
     << "set grid\nset key top right\nset format y \"%.7g\"\n"
     << "set multiplot layout " << rows << "," << figure.columns << " title '" << figure.title
     << "'\n"
     << plots.str() << "unset multiplot\n";
  WriteFileAtomically(figure.Script(out), gp.str());
  return figure.Script(out);
}

}  // namespace blocksim
