// Whole closed-loop runs on robots from URDF files, on each engine, timed in one process (a
// timed program, not a Google Benchmark: each row is a 22 s run):
//   - urdf_tracking's run of models/three_link_arm.urdf: its parameter file, AF_DSMC_DF, the
//     paper's sine on every joint for 20 s after the 2 s pre-roll, logged as urdf_tracking logs
//   - a 7-joint spatial chain (bench/serial_chain.h) swinging freely under gravity for 20 s
//     (RK4 at 10 kHz): the paper's gains on every joint do not hold it (light outer links, as
//     docs/robots.md says of the 3-joint arm's wrist), so this run has the plant alone
//   - the rate of the shipped 3-joint study (studies/three_link_robustness.yaml): its AF_DSMC_DF
//     cell's samples through RunMonteCarlo on one thread
// Prints wall time, derivative evaluations, time per evaluation and the ratio Simbody/Featherstone.
//   taskset -c 0 build/bench/robot_runs [samples=4]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "bench/serial_chain.h"
#include "blocks/trajectories/sine_trajectory.h"
#include "diagrams/params_files.h"
#include "diagrams/study.h"
#include "framework/analysis/monte_carlo.h"
#include "framework/simulator.h"
#include "multibody/rigid_body_arm.h"
#include "multibody/urdf_loader.h"

using namespace blocksim;

namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

std::unique_ptr<JointTrajectory> PaperSine(int n) {
  return std::make_unique<SineTrajectory>(Vector::Constant(n, 0.005), 1.2566);
}

struct Timed {
  double wall_s;
  ClosedLoopRun run;
};

Timed Track(RobotSetup setup, const RobotDescription& robot, Engine engine,
            const RobotRunOptions& options) {
  UseEngine(setup, robot, engine);
  const auto t0 = Clock::now();
  ClosedLoopRun run =
      RunRobotTracking(setup, Variant::kAfDsmcDf, PaperSine(robot.num_joints()), 20.0, options);
  return {Seconds(Clock::now() - t0), std::move(run)};
}

// Prints one engine's row, Simbody's first; Featherstone's ends with its gain over Simbody's
// `figure` (a time, or a rate when `is_rate`).
void PrintRow(const std::string& what, Engine engine, const std::string& figures, double figure,
              bool is_rate, double& simbody_figure) {
  std::printf("%-34s %-12s %s", what.c_str(), NameOf(EngineNames(), engine), figures.c_str());
  if (engine == Engine::kSimbody) {
    simbody_figure = figure;
    std::printf("\n");
  } else {
    std::printf("  (%.1fx)\n", is_rate ? figure / simbody_figure : simbody_figure / figure);
  }
}

std::string TimeAndEvaluations(double wall_s, std::int64_t evaluations) {
  char text[128];
  std::snprintf(text, sizeof text, "%7.3f s  %lld evaluations  %6.3f us each", wall_s,
                static_cast<long long>(evaluations),
                1e6 * wall_s / static_cast<double>(evaluations));
  return text;
}

void CompareEngines(const std::string& what, const RobotDescription& robot, const RobotSetup& setup,
                    const RobotRunOptions& options) {
  double simbody_s = 0;
  for (Engine engine : {Engine::kSimbody, Engine::kFeatherstone}) {
    const Timed t = Track(setup, robot, engine, options);
    PrintRow(what, engine,
             TimeAndEvaluations(t.wall_s, t.run.integrator.derivative_evaluations) + "  " +
                 (t.run.diverged ? "diverged: " + t.run.stop_reason : "tracked"),
             t.wall_s, false, simbody_s);
  }
}

void FreeSwing(const std::string& what, const RobotDescription& robot) {
  double simbody_s = 0;
  for (Engine engine : {Engine::kSimbody, Engine::kFeatherstone}) {
    const RigidBodyArm arm(robot, engine);
    Simulator sim(arm);
    const int n = arm.num_joints();
    auto& c = sim.get_mutable_context();
    double phase = 0.5;
    bench::PerturbState(c.upd_continuous_state().data(), n, phase);
    c.FixInputPort(arm.get_input_port("tau"), Vector::Zero(n));
    const auto t0 = Clock::now();
    sim.AdvanceTo(20.0);
    const double wall_s = Seconds(Clock::now() - t0);
    PrintRow(what, engine,
             TimeAndEvaluations(wall_s, sim.integrator_stats().derivative_evaluations), wall_s,
             false, simbody_s);
  }
}

// Samples per second of the shipped 3-joint study (studies/three_link_robustness.yaml), its
// AF_DSMC_DF cell, on one thread: the samples the study itself runs.
void StudyRate(const std::string& root, int samples) {
  std::ifstream in(root + "/studies/three_link_robustness.yaml");
  std::ostringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string relative = "robot: models/";
  yaml.replace(yaml.find(relative), relative.size(), "robot: " + root + "/models/");
  Study study = ParseStudy(yaml, "studies/three_link_robustness.yaml");
  const StudyCell cell{&ScenarioByName("sine"), Variant::kAfDsmcDf};
  double simbody_rate = 0;
  for (Engine engine : {Engine::kSimbody, Engine::kFeatherstone}) {
    UseEngine(study.robot_params.setup, study.robot, engine);
    MonteCarloOptions mc;
    mc.base_seed = study.seed;
    mc.num_threads = 1;
    const auto t0 = Clock::now();
    const auto results = RunMonteCarlo(
        samples,
        [&](std::int64_t, std::uint64_t seed) { return RunStudySample(study, cell, seed); }, mc);
    const double rate = samples / Seconds(Clock::now() - t0);
    int diverged = 0;
    for (const auto& r : results) diverged += !r.error.empty() || r.output.values.back() > 0;
    char figures[96];
    std::snprintf(figures, sizeof figures, "%7.3f samples/s (%d samples, %d diverged)", rate,
                  samples, diverged);
    PrintRow("3-joint study, AF_DSMC_DF cell", engine, figures, rate, true, simbody_rate);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int samples = argc > 1 ? std::atoi(argv[1]) : 4;
  if (samples < 1) {
    std::fprintf(stderr, "error: the number of samples must be >= 1, got '%s'\n", argv[1]);
    return 2;
  }
  const std::string models = std::string(BLOCKSIM_SOURCE_DIR) + "/models";
  const RobotDescription arm = LoadUrdf(models + "/three_link_arm.urdf");
  const RobotParams params = ReadRobotParams(models + "/three_link_arm.yaml", arm, arm);
  CompareEngines("three_link_arm.urdf, 20 s", arm, params.setup, params.run);
  FreeSwing("7-joint chain, free, 20 s", bench::SerialChain(7));
  StudyRate(BLOCKSIM_SOURCE_DIR, samples);
  return 0;
}
