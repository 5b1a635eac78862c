#include "examples/loop_analysis/loop_report.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <sstream>

#include "examples/common/external_tools.h"
#include "examples/common/text_output.h"
#include "framework/analysis/job_pool.h"
#include "framework/fields.h"
#include "framework/format.h"

namespace fs = std::filesystem;

namespace blocksim {

namespace {

std::string Fixed(double v, int digits) {
  if (std::isnan(v)) return "-";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}
std::string Short(double v) {  // four significant digits: the table's; the CSV has them all
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}
std::string Db(double factor) { return factor > 0 ? Fixed(20 * std::log10(factor), 1) : "-inf"; }
std::string Ms(double s) { return Fixed(1e3 * s, 2); }

// "xi2_filter.xi[0] 41%, arm.q[0] 20%"
std::string StatesOf(const Mode& m) {
  std::string s;
  for (const auto& [name, share] : m.states)
    s += (s.empty() ? "" : ", ") + name + " " + Fixed(100 * share, 0) + "%";
  return s;
}

// "W2_1 48, W2_2 49": the blocks the neutral modes live in, with how many.
std::string NeutralStates(const std::vector<Mode>& modes) {
  std::vector<std::pair<std::string, int>> blocks;
  for (const Mode& m : modes) {
    if (!m.neutral || m.states.empty()) continue;
    const std::string& state = m.states.front().first;
    const std::string block = state.substr(0, state.rfind('.'));
    auto it =
        std::find_if(blocks.begin(), blocks.end(), [&](const auto& b) { return b.first == block; });
    if (it == blocks.end()) {
      blocks.emplace_back(block, 1);
    } else {
      ++it->second;
    }
  }
  std::string s;
  for (const auto& [block, count] : blocks)
    s += (s.empty() ? "" : ", ") + block + " " + std::to_string(count);
  return s.empty() ? "none" : "mostly in " + s;
}

// The frequencies of the figures: from 0.1 rad/s to the Nyquist frequency.
Vector FigureFrequencies(double period_s) { return LogFrequencies(0.1, M_PI / period_s, 600); }

void PrintMarginsTable(const LoopAnalysis& a, std::ostream& out) {
  const double T = a.loop.period_s;
  out << "  joint  GM [dB]  at [rad/s]  GM- [dB]  PM [deg]  w_c [rad/s]  DM [ms]  DM [samples]  "
         "disk a  "
         "disk gain [dB]   disk phase [deg]\n";
  for (std::size_t j = 0; j < a.joints.size(); ++j) {
    const LoopMargins& m = a.joints[j];
    char line[256];
    std::snprintf(line, sizeof line,
                  "  %-5zu  %7s  %10s  %8s  %8s  %11s  %7s  %12s  %6s  %6s .. %-6s  %s\n", j + 1,
                  Db(m.gain_margin).c_str(), Fixed(m.phase_crossover_rad_s, 1).c_str(),
                  Db(m.gain_reduction_margin).c_str(), Fixed(m.phase_margin_deg, 1).c_str(),
                  Fixed(m.gain_crossover_rad_s, 1).c_str(), Ms(m.delay_margin_s).c_str(),
                  Fixed(m.delay_margin_s / T, 2).c_str(), Fixed(m.disk_margin, 3).c_str(),
                  Db(m.disk_gain_low).c_str(), Db(m.disk_gain_high).c_str(),
                  Fixed(m.disk_phase_deg, 1).c_str());
    out << line;
  }
  out << "  all joints at once (MIMO disk, a lower bound): a = " << Fixed(a.mimo.alpha, 3)
      << ", gain " << Db(a.mimo.gain_low) << " .. " << Db(a.mimo.gain_high) << " dB, phase +-"
      << Fixed(a.mimo.phase_deg, 1) << " deg (worst at " << Fixed(a.mimo.worst_rad_s, 1)
      << " rad/s)\n";
  const Stability& d = a.with_one_more_sample;
  out << "  with one more sample of delay in every joint (L z^-1): spectral radius "
      << Fixed(d.loop_radius, 6) << ": " << (d.stable ? "stable" : "UNSTABLE") << "\n";
}

}  // namespace

void PrintAnalysis(const LoopAnalysis& a, const std::string& title, int num_modes,
                   std::ostream& out) {
  const double T = a.map.period_s;
  out << "loop analysis: " << title << ", at t = " << FormatNumber(a.at_s)
      << " s, over one sample (T = " << FormatNumber(1e3 * T) << " ms)\n";
  for (const std::string& note : a.notes) out << "  note: " << note << "\n";
  out << "  state: " << a.map.A.rows() << " entries; difference check " << Sci(a.map.error_estimate)
      << (a.map.trusted ? " (trusted)" : " (NOT trusted: " + a.map.worst_entry + ")") << "\n";
  std::string drifting;
  const double drift = a.map.EquilibriumMiss(&drifting);
  out << "  the point is "
      << (drift > 1e-9 ? "on a trajectory, not an equilibrium (largest change over the sample: " +
                             Sci(drift) + " in " + drifting + "): a frozen-time picture"
                       : "an equilibrium")
      << "\n";
  const Stability& st = a.stability;
  out << "  spectral radius " << Fixed(st.loop_radius, 6) << " without the " << st.num_neutral
      << " neutral multipliers at 1 (" << NeutralStates(a.modes)
      << "): " << (st.stable ? "stable" : "UNSTABLE") << "\n";
  out << "  least stable modes (multiplier |l|, continuous equivalent s = ln(l)/T, the states they "
         "live in):\n";
  for (int k = 0; k < num_modes && k < static_cast<int>(a.modes.size()) && !a.modes[k].neutral;
       ++k) {
    const Mode& m = a.modes[k];
    char line[160];
    std::snprintf(line, sizeof line, "    |l| = %.8f%s  s = %9.3f %s %8.3fj rad/s  (%6.2f Hz)  ",
                  m.magnitude, m.conjugate_pair ? " (pair)" : "       ", m.s.real(),
                  m.s.imag() < 0 ? "-" : "+", std::abs(m.s.imag()), m.frequency_hz);
    out << line << StatesOf(m) << "\n";
  }
  out << "  margins of each joint's loop, broken at the held voltage ("
      << a.loop.channel_names.front() << " ...), the others closed:\n";
  PrintMarginsTable(a, out);
}

void WriteLoopFigures(const LoopAnalysis& a, const std::string& title, const fs::path& dir,
                      std::ostream& out) {
  std::ostringstream multipliers;
  multipliers << "re,im,magnitude\n";
  const Eigen::VectorXcd lambda = a.map.A.eigenvalues();
  for (const auto& l : lambda)
    multipliers << FormatNumber(l.real()) << "," << FormatNumber(l.imag()) << ","
                << FormatNumber(std::abs(l)) << "\n";
  WriteFileAtomically(dir / "multipliers.csv", multipliers.str());

  const Vector omega = FigureFrequencies(a.loop.period_s);
  const int n = a.loop.num_channels();
  std::vector<Bode> bode;
  std::vector<std::vector<Eigen::MatrixXcd>> response;
  for (int j = 0; j < n; ++j) {
    response.push_back(a.loop.Channel(j).At(omega));
    bode.push_back(BodeOf(response.back(), omega));
  }
  std::ostringstream csv, nyquist;
  csv << "omega_rad_s";
  nyquist << "omega_rad_s";
  for (int j = 1; j <= n; ++j) {
    csv << ",L" << j << "_db,L" << j << "_phase_deg";
    nyquist << ",L" << j << "_re,L" << j << "_im";
  }
  csv << "\n";
  nyquist << "\n";
  for (Eigen::Index k = 0; k < omega.size(); ++k) {
    csv << FormatNumber(omega[k]);
    nyquist << FormatNumber(omega[k]);
    for (int j = 0; j < n; ++j) {
      csv << "," << FormatNumber(bode[j].magnitude_db[k]) << ","
          << FormatNumber(bode[j].phase_deg[k]);
      nyquist << "," << FormatNumber(response[j][k](0, 0).real()) << ","
              << FormatNumber(response[j][k](0, 0).imag());
    }
    csv << "\n";
    nyquist << "\n";
  }
  WriteFileAtomically(dir / "loop_bode.csv", csv.str());
  WriteFileAtomically(dir / "loop_nyquist.csv", nyquist.str());

  const std::string head =
      "set terminal pngcairo noenhanced size 900,700\nset datafile separator ','\n"
      "set datafile columnheaders\nset grid\n";
  std::ostringstream gp;
  gp << head << "set output '" << (dir / "bode.png").string()
     << "'\nset multiplot layout 2,1 title 'L(z) per joint: " << title
     << "'\nset logscale x\nset ylabel '|L| [dB]'\nplot ";
  for (int j = 1; j <= n; ++j)
    gp << (j > 1 ? ", " : "") << "'" << (dir / "loop_bode.csv").string() << "' using 1:'L" << j
       << "_db' with lines lw 1.5 title 'joint " << j << "'";
  gp << ", 0 with lines dt 2 lc 'black' notitle\nset ylabel 'phase [deg]'\nset xlabel 'omega "
        "[rad/s]'\nplot ";
  for (int j = 1; j <= n; ++j)
    gp << (j > 1 ? ", " : "") << "'" << (dir / "loop_bode.csv").string() << "' using 1:'L" << j
       << "_phase_deg' with lines lw 1.5 title 'joint " << j << "'";
  gp << ", -180 with lines dt 2 lc 'black' notitle\nunset multiplot\n";
  WriteFileAtomically(dir / "bode.gp", gp.str());

  std::ostringstream ny;
  ny << head << "set output '" << (dir / "nyquist.png").string()
     << "'\nset title 'Nyquist of L per joint (0.1 rad/s to pi/T): " << title
     << "'\nset xlabel 'Re L'\nset ylabel 'Im L'\nset size ratio -1\nset xrange [-3:3]\nset yrange "
        "[-3:3]\n"
     << "set parametric\nset trange [0:2*pi]\nplot ";
  for (int j = 1; j <= n; ++j)
    ny << "'" << (dir / "loop_nyquist.csv").string() << "' using 'L" << j << "_re':'L" << j
       << "_im' with lines lw 1.5 title 'joint " << j << "', ";
  ny << "cos(t), sin(t) with lines dt 2 lc 'gray' title '|L| = 1', '+' using (-1):(0) with points "
        "pt 2 ps 2 lc 'black' title '-1'\n";
  WriteFileAtomically(dir / "nyquist.gp", ny.str());

  out << "wrote " << (dir / "multipliers.csv").string() << ", " << (dir / "loop_bode.csv").string()
      << ", " << (dir / "loop_nyquist.csv").string() << "\n";
  for (const char* figure : {"bode", "nyquist"}) {
    const fs::path png = dir / (std::string(figure) + ".png");
    if (DrawFigure(dir / (std::string(figure) + ".gp"), png)) {
      out << "drew " << png.string() << "\n";
    } else {
      out << "could not draw " << png.string() << " (gnuplot)\n";
    }
  }
}

std::vector<double> Sweep::Values() const {
  std::vector<double> v;
  for (int k = 0; k < count; ++k) {
    const double f = static_cast<double>(k) / (count - 1);
    v.push_back(log ? low * std::pow(high / low, f) : low + (high - low) * f);
  }
  return v;
}

Sweep ParseSweep(const std::string& text, const ExperimentOptions& options) {
  auto fail = [&](const std::string& why) -> Sweep {
    throw std::invalid_argument("--sweep '" + text + "': " + why + " (NAME=LOW:HIGH[:log]:N)");
  };
  const auto equals = text.find('=');
  if (equals == std::string::npos || equals == 0) return fail("no NAME=");
  Sweep s;
  s.name = text.substr(0, equals);
  std::vector<std::string> parts;
  std::stringstream rest(text.substr(equals + 1));
  for (std::string part; std::getline(rest, part, ':');) parts.push_back(part);
  if (parts.size() == 4) {
    if (parts[2] != "log") return fail("the third part must be 'log'");
    s.log = true;
    parts.erase(parts.begin() + 2);
  }
  if (parts.size() != 3) return fail("expected LOW:HIGH:N or LOW:HIGH:log:N");
  auto number = [&](const std::string& p, double* v) {
    const auto [end, error] = std::from_chars(p.data(), p.data() + p.size(), *v);
    if (error != std::errc() || end != p.data() + p.size() || !std::isfinite(*v))
      fail("'" + p + "' is not a finite number");
  };
  double count = 0;
  number(parts[0], &s.low);
  number(parts[1], &s.high);
  number(parts[2], &count);
  if (count != std::floor(count) || count < 2 || count > 10000)
    fail("N must be a whole number in [2, 10000]");
  s.count = static_cast<int>(count);
  if (!(s.low < s.high)) fail("LOW must be below HIGH");
  if (s.log && !(s.low > 0)) fail("a log sweep needs LOW > 0");
  ExperimentOptions probe = options;  // the name, and every value within the field's limits
  for (double v : s.Values()) SetNumberField(probe, s.name, v);
  return s;
}

SweepResults RunSweep(const Sweep& sweep, const Scenario& scenario, Variant variant,
                      const ExperimentOptions& options, const LoopAnalysisOptions& analysis) {
  SweepResults r{sweep, {}};
  const std::vector<double> values = sweep.Values();
  r.points.resize(values.size());
  std::mutex print;
  int done = 0;
  RunJobs(values.size(), 0, [&](std::size_t k) {
    SweepPoint& p = r.points[k];
    p.value = values[k];
    ExperimentOptions o = options;
    SetNumberField(o, sweep.name, p.value);
    try {
      const LoopAnalysis a = AnalyzeExperimentLoop(scenario, variant, o, analysis);
      p.spectral_radius = a.stability.loop_radius;
      p.joints = a.joints;
      p.mimo = a.mimo;
    } catch (const std::exception& e) {  // a run that stopped is a point of the map
      p.error = e.what();
    }
    const std::lock_guard<std::mutex> lock(print);
    std::fprintf(stderr, "\rsweep: %d of %zu", ++done, values.size());
  });
  std::fprintf(stderr, "\n");
  return r;
}

void WriteSweep(const SweepResults& r, const std::string& title, const fs::path& dir,
                std::ostream& out) {
  const int n = r.points.empty() || r.points[0].joints.empty()
                    ? 2
                    : static_cast<int>(r.points[0].joints.size());
  std::ostringstream csv;
  csv << CsvField(r.sweep.name) << ",spectral_radius,stable";
  for (int j = 1; j <= n; ++j)
    csv << ",gm" << j << "_db,pm" << j << "_deg,dm" << j << "_ms,disk" << j;
  csv << ",mimo_disk,error\n";
  out << "stability map: " << title << ", " << r.sweep.name << " from " << FormatNumber(r.sweep.low)
      << " to " << FormatNumber(r.sweep.high) << "\n  " << r.sweep.name
      << "  spectral radius  DM per joint [ms]  PM per joint [deg]\n";
  for (const SweepPoint& p : r.points) {
    csv << FormatNumber(p.value);
    if (!p.error.empty()) {
      csv << ",,";
      for (int j = 0; j < n; ++j) csv << ",,,,";
      csv << "," << CsvField(p.error) << "\n";
      out << "  " << Short(p.value) << "  (not analysed: " << p.error << ")\n";
      continue;
    }
    csv << "," << FormatNumber(p.spectral_radius) << "," << (p.spectral_radius < 1 ? 1 : 0);
    std::string dms, pms;
    for (const LoopMargins& m : p.joints) {
      csv << "," << FormatNumber(20 * std::log10(m.gain_margin)) << ","
          << FormatNumber(m.phase_margin_deg) << "," << FormatNumber(1e3 * m.delay_margin_s) << ","
          << FormatNumber(m.disk_margin);
      dms += " " + Ms(m.delay_margin_s);
      pms += " " + Fixed(m.phase_margin_deg, 1);
    }
    csv << "," << FormatNumber(p.mimo.alpha) << ",\n";
    out << "  " << Short(p.value) << "  " << Fixed(p.spectral_radius, 6)
        << (p.spectral_radius < 1 ? "" : " UNSTABLE") << "  " << dms << "  " << pms << "\n";
  }
  WriteFileAtomically(dir / "sweep.csv", csv.str());
  const std::string data = (dir / "sweep.csv").string();
  std::ostringstream gp;
  gp << "set terminal pngcairo noenhanced size 900,800\nset output '"
     << (dir / "stability_map.png").string()
     << "'\nset datafile separator ','\nset datafile columnheaders\nset grid\n"
     << (r.sweep.log ? "set logscale x\n" : "")
     << "set multiplot layout 2,1 title 'stability map: " << title
     << "'\nset ylabel 'spectral radius'\nplot '" << data
     << "' using 1:2 with linespoints lw 1.5 title 'max |multiplier|', 1 with lines dt 2 lc "
        "'black' title 'stability limit'\n"
     << "set ylabel 'delay margin [ms]'\nset xlabel '" << r.sweep.name << "'\nplot ";
  for (int j = 1; j <= n; ++j)
    gp << (j > 1 ? ", " : "") << "'" << data << "' using 1:'dm" << j
       << "_ms' with linespoints lw 1.5 title 'joint " << j << "'";
  gp << ", 1 with lines dt 2 lc 'black' title 'one sample'\nunset multiplot\n";
  WriteFileAtomically(dir / "stability_map.gp", gp.str());
  out << "wrote " << data << "\n";
  const fs::path png = dir / "stability_map.png";
  out << (DrawFigure(dir / "stability_map.gp", png) ? "drew " : "could not draw (gnuplot) ")
      << png.string() << "\n";
}

}  // namespace blocksim
