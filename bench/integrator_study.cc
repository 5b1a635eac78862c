// RK4 at 10 kHz against RK45 at several tolerances, over the paper's 20 runs: how far each
// moves every RMS error from RK4's, and what it costs in steps and derivative evaluations per
// simulated second. RK4 at 20 kHz is in the table too: how well RK4 itself has converged.
// Deviations are the worst over both links, for AF_DSC and the switching variants of the
// paper's scenarios, and for sine_nograv apart (CONTROL.md 9: there the torque hovers at the
// deadzone's edge and last-bit differences grow by factors).
//   build/bench/integrator_study [--plant analytic|simbody] [--tolerances 1e-6:1e-12,...]
// A tolerance may carry a maximum step, rtol:atol:max_step_s.
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <sstream>
#include <thread>

#include "diagrams/experiment.h"
#include "examples/common/command_line.h"

using namespace blocksim;

namespace {

struct Config {
  std::string label;
  SimulatorConfig simulator;
};

// The worst deviation of a group of runs, and the runs beyond the bound for the group.
struct Worst {
  explicit Worst(double bound) : bound(bound) {}
  double bound;
  double deviation = 0;  // max |ΔRMS| / RMS_RK4 over both links
  std::string run;
  int beyond = 0;  // runs × links over the bound
  void Add(double d, const RunResult& r, int joint) {
    if (d > bound) ++beyond;
    if (d <= deviation) return;
    deviation = d;
    run = r.scenario + " " + r.variant + " link " + std::to_string(joint + 1);
  }
  std::string Format() const {
    std::string text = Sci(deviation) + " (" + (run.empty() ? "-" : run) + ")";
    if (bound > 0) text += "; over " + Sci(bound) + ": " + std::to_string(beyond);
    return text;
  }
  static std::string Sci(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1e", v);
    return text;
  }
};

struct Summary {
  // The paper's scenarios: AF_DSC (bound 1e-3), the four switching variants (bound 2 %).
  Worst dsc{1e-3}, switching{0.02};
  Worst nograv{0};  // sine_nograv, every variant: torque at the deadzone edge, no bound
  double evals_per_s_min = 1e300, evals_per_s_max = 0, evals_per_s_total = 0;
  double steps_per_s_total = 0;
  double rejected_per_s_total = 0;
  double simulated_s = 0;
  double wall_s = 0;
};

std::vector<RunResult> RunAll(const SimulatorConfig& simulator, ArmBackend backend) {
  std::vector<std::pair<const Scenario*, Variant>> jobs;
  for (const Scenario& s : AllScenarios())
    for (Variant v : AllVariants()) jobs.emplace_back(&s, v);
  ExperimentOptions options;
  options.backend = backend;
  options.simulator = simulator;
  options.estimates_log_period_s = 0;
  options.w2_log_period_s = 0;
  std::vector<RunResult> results(jobs.size());
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t k = next++; k < jobs.size(); k = next++)
      results[k] = RunExperiment(*jobs[k].first, jobs[k].second, options);
  };
  std::thread a(work), b(work);
  a.join();
  b.join();
  return results;
}

Summary Compare(const std::vector<RunResult>& reference, const std::vector<RunResult>& runs,
                double preroll_s) {
  Summary s;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const RunResult& r = runs[k];
    for (int j = 0; j < 2; ++j) {
      const double rel = std::abs(r.rms_rad[j] - reference[k].rms_rad[j]) / reference[k].rms_rad[j];
      if (r.scenario == "sine_nograv") s.nograv.Add(rel, r, j);
      else (r.variant == "AF_DSC" ? s.dsc : s.switching).Add(rel, r, j);
    }
    const double simulated = r.stop_time_s + preroll_s;
    const double evals_per_s = static_cast<double>(r.integrator.derivative_evaluations) / simulated;
    s.evals_per_s_min = std::min(s.evals_per_s_min, evals_per_s);
    s.evals_per_s_max = std::max(s.evals_per_s_max, evals_per_s);
    s.evals_per_s_total += static_cast<double>(r.integrator.derivative_evaluations);
    s.steps_per_s_total += static_cast<double>(r.integrator.steps);
    s.rejected_per_s_total += static_cast<double>(r.integrator.rejected_steps);
    s.simulated_s += simulated;
    s.wall_s += r.wall_s;
  }
  s.evals_per_s_total /= s.simulated_s;
  s.steps_per_s_total /= s.simulated_s;
  s.rejected_per_s_total /= s.simulated_s;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  std::string plant = "analytic";
  std::string tolerances = "1e-5:1e-9,1e-6:1e-10,1e-6:1e-12,1e-7:1e-12,1e-8:1e-13";
  CommandLine app("RK4 against RK45 over the paper's 20 runs");
  app.Add("--plant", plant, "simbody | analytic").ShowDefault();
  app.Add("--tolerances", tolerances, "RK45 rtol:atol[:max_step_s], comma-separated").ShowDefault();
  if (const auto exit_code = app.Parse(argc, argv)) return *exit_code;

  std::vector<Config> configs;
  ArmBackend backend;
  try {
    backend = ParseArmBackend(plant);
    SimulatorConfig rk4_20k;
    rk4_20k.rk4_step_s = 5e-5;
    configs.push_back({"RK4 20 kHz", rk4_20k});
    std::stringstream list(tolerances);
    for (std::string item; std::getline(list, item, ',');) {
      std::vector<std::string> fields;
      std::stringstream parts(item);
      for (std::string f; std::getline(parts, f, ':');) fields.push_back(f);
      if (fields.size() < 2 || fields.size() > 3) {
        throw std::invalid_argument("'" + item + "': expected rtol:atol or rtol:atol:max_step_s");
      }
      SimulatorConfig c;
      c.scheme = IntegrationScheme::kRk45;
      std::string label = "RK45 rtol " + fields[0] + " atol " + fields[1];
      try {
        c.rk45.rtol = std::stod(fields[0]);
        c.rk45.atol = std::stod(fields[1]);
        if (fields.size() == 3) {
          c.rk45.max_step_s = std::stod(fields[2]);
          label += " max step " + fields[2] + " s";
        }
      } catch (const std::logic_error&) {
        throw std::invalid_argument("'" + item + "': not numbers");
      }
      Rk45Integrator check(c.rk45);  // names a bad tolerance before any run
      configs.push_back({label, c});
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }

  const double preroll_s = ExperimentOptions{}.preroll_s;
  const std::vector<RunResult> reference = RunAll(SimulatorConfig{}, backend);
  const Summary self = Compare(reference, reference, preroll_s);
  std::printf("plant %s, 20 runs, %.0f s simulated; deviation = max |RMS - RMS(RK4 10 kHz)| / RMS(RK4 10 kHz)\n\n",
              plant.c_str(), self.simulated_s);
  std::printf("| integrator | paper scenarios: AF_DSC | paper scenarios: switching variants | sine_nograv | evaluations per simulated s (min / all / max) | steps (rejected) per simulated s | run wall (sum) |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  auto row = [](const std::string& label, const Summary& s) {
    std::printf("| %s | %s | %s | %s | %.0f / %.0f / %.0f | %.0f (%.0f) | %.2f s |\n", label.c_str(),
                s.dsc.Format().c_str(), s.switching.Format().c_str(), s.nograv.Format().c_str(),
                s.evals_per_s_min, s.evals_per_s_total, s.evals_per_s_max, s.steps_per_s_total,
                s.rejected_per_s_total, s.wall_s);
    std::fflush(stdout);
  };
  row("RK4 10 kHz (reference)", self);
  for (const Config& c : configs) row(c.label, Compare(reference, RunAll(c.simulator, backend), preroll_s));
  return 0;
}
