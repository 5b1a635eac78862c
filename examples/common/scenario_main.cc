#include "examples/common/scenario_main.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "diagrams/experiment.h"
#include "examples/common/command_line.h"

namespace blocksim {

int ScenarioMain(int argc, char** argv, const std::string& scenario_name, const std::string& what) {
  CommandLine app("blocksim: " + what);
  std::string variant_name = "AF_DSMC_DF", out_dir = "out/" + scenario_name, plant = "simbody",
              integrator = "rk4";
  bool literal = false;
  app.Add("--variant", variant_name, JoinNames(VariantNames())).ShowDefault();
  app.Add("--out", out_dir, "output folder").ShowDefault();
  app.Add("--plant", plant, JoinNames(ArmBackendNames())).ShowDefault();
  app.Add("--integrator", integrator, JoinNames(IntegrationSchemeNames())).ShowDefault();
  app.AddFlag("--table2-literal", literal,
              "use Table 2 read literally (CONTROL.md I1-I2: diverges)");
  std::string reference;
  app.Add("--reference", reference,
          "a joint reference CSV (t, q1, q2[, dq1, dq2]) in place of the built-in trajectory");
  if (const auto exit_code = app.Parse(argc, argv)) return *exit_code;
  try {
    const Variant variant = ParseVariant(variant_name);
    ExperimentOptions options;
    options.backend = ParseArmBackend(plant);
    options.simulator.scheme = ParseIntegrationScheme(integrator);
    if (literal) options.controller = ControllerParams::Table2Literal();
    options.reference_csv = reference;
    std::filesystem::create_directories(out_dir);
    const RunResult r = RunExperiment(ScenarioByName(scenario_name), variant, options);
    std::printf("%s %s: RMS q1 = %.4e rad, q2 = %.4e rad (%.2f s wall, %lld derivative evaluations)\n",
                r.scenario.c_str(), r.variant.c_str(), r.rms_rad[0], r.rms_rad[1], r.wall_s,
                static_cast<long long>(r.integrator.derivative_evaluations));
    if (r.diverged) std::printf("stopped: %s\n", r.stop_reason.c_str());
    const std::string csv = out_dir + "/" + r.scenario + "_" + r.variant + ".csv";
    WriteCsv(csv, {&r.tracking, &r.estimates});
    std::printf("wrote %s\n", csv.c_str());
    return r.diverged ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace blocksim
