// loop_analysis: why the paper's loop is stable or not. Runs the experiment to a time, takes the
// map over one controller sample there and prints its multipliers, the dominant modes and the
// states they live in, and each joint's margins with the loop broken at the held voltage; draws
// the Bode and Nyquist plots of L. --sweep repeats it over one parameter: a stability map.
//
//   build/examples/loop_analysis --variant AF_DSMC --scenario sine --sensors delay
//   build/examples/loop_analysis --variant AF_DSC --sweep controller.k1=10:1000:log:12
#include "diagrams/loop_analysis.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "diagrams/params_files.h"
#include "examples/common/command_line.h"
#include "examples/loop_analysis/loop_report.h"

namespace fs = std::filesystem;
using namespace blocksim;

namespace {

struct Settings {
  std::string variant = "AF_DSMC", scenario = "sine", sensors = "ideal", params, plant = "simbody",
              sweep, out = "out/loop_analysis";
  double at = 0;
  int modes = 6;
  bool table2_literal = false;
};

ExperimentOptions OptionsInForce(Settings& s, const CommandLine& app) {
  ExperimentOptions options;
  const bool file = !s.params.empty();
  if (file) ReadExperimentParams(s.params, &options);
  auto given = [&](const char* flag) { return !file || app.Given(flag); };
  if (given("--plant")) options.backend = ParseArmBackend(s.plant);
  if (s.table2_literal) options.controller = ControllerParams::Table2Literal();
  if (!given("--sensors")) s.sensors = options.sensors.EffectsName();
  options.sensors = options.sensors.SwitchedTo(s.sensors);
  return options;
}

void AddOptions(CommandLine& app, Settings& s) {
  app.Add("--variant", s.variant, JoinNames(VariantNames())).ShowDefault();
  std::string scenarios;
  for (const Scenario& sc : AllScenarios()) scenarios += (scenarios.empty() ? "" : ", ") + sc.name;
  app.Add("--scenario", s.scenario, scenarios).ShowDefault();
  app.Add("--sensors", s.sensors,
          "ideal | realistic | a comma-separated list of effects (quantizers are passed "
          "through: they have no derivative)")
      .ShowDefault();
  app.Add("--params", s.params, "a params file (YAML, as reproduce_paper --print-params writes)");
  app.Add("--plant", s.plant, JoinNames(ArmBackendNames())).ShowDefault();
  app.Add("--at", s.at, "the time on the run where the loop is linearized (s)")
      .Check(cli::kFinite)
      .ShowDefault();
  app.AddFlag(
      "--table2-literal", s.table2_literal,
      "the paper's Table 2 read literally (CONTROL.md I1-I2) in place of CONTROL.md's gains");
  app.Add("--modes", s.modes, "how many modes to print").ShowDefault();
  app.Add("--sweep", s.sweep,
          "NAME=LOW:HIGH[:log]:N over one number field of the params (controller.k1, "
          "controller.k1[0], sensors.velocity_cutoff_hz, ...): a stability map");
  app.Add("--out", s.out, "output folder").ShowDefault();
}

}  // namespace

int main(int argc, char** argv) {
  CommandLine app{"Linearize the paper's loop over one sample: multipliers, modes, margins"};
  Settings s;
  AddOptions(app, s);
  if (auto code = app.Parse(argc, argv)) return *code;
  ExperimentOptions options;
  Variant variant{};
  const Scenario* scenario = nullptr;
  std::optional<Sweep> sweep;
  LoopAnalysisOptions analysis;
  try {  // every argument is checked before anything runs or is written
    options = OptionsInForce(s, app);
    variant = ParseVariant(s.variant);
    scenario = &ScenarioByName(s.scenario);
    if (s.modes < 0)
      throw std::invalid_argument("--modes " + std::to_string(s.modes) + ": must be >= 0");
    if (!s.sweep.empty()) sweep = ParseSweep(s.sweep, options);
    analysis.at_s = s.at;
    CheckAnalysisTime(*scenario, options, analysis);
    fs::create_directories(s.out);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  const std::string title =
      VariantName(variant) + " on " + scenario->name + ", sensors " + s.sensors;
  try {
    if (sweep) {
      WriteSweep(RunSweep(*sweep, *scenario, variant, options, analysis), title, s.out, std::cout);
      return 0;
    }
    const LoopAnalysis a = AnalyzeExperimentLoop(*scenario, variant, options, analysis);
    PrintAnalysis(a, title, s.modes, std::cout);
    WriteLoopFigures(a, title, s.out, std::cout);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
