// Whole closed-loop runs on robots from URDF files, on each engine, timed in one process (a
// timed program, not a Google Benchmark: each row is a 22 s run):
//   - urdf_tracking's run of models/three_link_arm.urdf: its parameter file, AF_DSMC_DF, the
//     paper's sine on every joint for 20 s after the 2 s pre-roll, logged as urdf_tracking logs
//   - a 7-joint spatial chain (bench/serial_chain.h) swinging freely under gravity for 20 s
//     (RK4 at 10 kHz): the paper's gains on every joint do not hold it (light outer links, as
//     docs/robots.md says of the 3-joint arm's wrist), so this run has the plant alone
//   - a robustness study's rate on the 3-joint arm: the run above without the estimates log, on
//     plants whose link masses are each drawn ±10 % (uniform), through RunMonteCarlo on one thread
// Prints wall time, derivative evaluations, time per evaluation and the ratio Simbody/Featherstone.
//   taskset -c 0 build/bench/robot_runs [samples=4]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench/serial_chain.h"
#include "blocks/trajectories/sine_trajectory.h"
#include "diagrams/params_files.h"
#include "framework/analysis/monte_carlo.h"
#include "framework/random.h"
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

void CompareEngines(const std::string& what, const RobotDescription& robot, const RobotSetup& setup,
                    const RobotRunOptions& options) {
  double simbody_s = 0;
  for (Engine engine : {Engine::kSimbody, Engine::kFeatherstone}) {
    const Timed t = Track(setup, robot, engine, options);
    const auto evaluations = t.run.integrator.derivative_evaluations;
    std::printf("%-34s %-12s %7.3f s  %lld evaluations  %6.3f us each  %s", what.c_str(),
                NameOf(EngineNames(), engine), t.wall_s, static_cast<long long>(evaluations),
                1e6 * t.wall_s / static_cast<double>(evaluations),
                t.run.diverged ? ("diverged: " + t.run.stop_reason).c_str() : "tracked");
    if (engine == Engine::kSimbody) {
      simbody_s = t.wall_s;
      std::printf("\n");
    } else {
      std::printf("  (%.1fx)\n", simbody_s / t.wall_s);
    }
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
    const auto evaluations = sim.integrator_stats().derivative_evaluations;
    std::printf("%-34s %-12s %7.3f s  %lld evaluations  %6.3f us each", what.c_str(),
                NameOf(EngineNames(), engine), wall_s, static_cast<long long>(evaluations),
                1e6 * wall_s / static_cast<double>(evaluations));
    if (engine == Engine::kSimbody) {
      simbody_s = wall_s;
      std::printf("\n");
    } else {
      std::printf("  (%.1fx)\n", simbody_s / wall_s);
    }
  }
}

// Samples per second of a study of the 3-joint arm with every link mass ±10 %.
void StudyRate(const RobotDescription& arm, const RobotParams& params, int samples) {
  RobotRunOptions options = params.run;
  options.logging.estimates_period_s = 0;
  options.logging.w2_period_s = 0;
  double simbody_rate = 0;
  for (Engine engine : {Engine::kSimbody, Engine::kFeatherstone}) {
    const SampleFunction sample = [&](std::int64_t, std::uint64_t seed) {
      RobotDescription plant = arm;
      for (std::size_t k = 0; k < plant.links.size(); ++k)
        plant.links[k].mass_kg *= 0.9 + 0.2 * UniformAt(seed, k);
      RobotSetup setup = params.setup;
      setup.plant.robot = plant;
      UseEngine(setup, arm, engine);  // the controller keeps the nominal model
      const ClosedLoopRun r =
          RunRobotTracking(setup, Variant::kAfDsmcDf, PaperSine(3), 20.0, options);
      return SampleOutput{{r.rms_rad[0], r.diverged ? 1.0 : 0.0}, r.stop_reason};
    };
    MonteCarloOptions mc;
    mc.num_threads = 1;
    const auto t0 = Clock::now();
    const auto results = RunMonteCarlo(samples, sample, mc);
    const double rate = samples / Seconds(Clock::now() - t0);
    int diverged = 0;
    for (const auto& r : results) diverged += !r.error.empty() || r.output.values.at(1) > 0;
    std::printf("%-34s %-12s %7.3f samples/s (%d samples, %d diverged)",
                "3-joint study, masses +-10 %", NameOf(EngineNames(), engine), rate, samples,
                diverged);
    if (engine == Engine::kSimbody) {
      simbody_rate = rate;
      std::printf("\n");
    } else {
      std::printf("  (%.1fx)\n", rate / simbody_rate);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int samples = argc > 1 ? std::atoi(argv[1]) : 4;
  if (samples < 1) {
    std::fprintf(stderr, "error: the number of samples must be >= 1, got '%s'\n", argv[1]);
    return 2;
  }
  const std::string models = BLOCKSIM_MODELS_DIR;
  const RobotDescription arm = LoadUrdf(models + "/three_link_arm.urdf");
  const RobotParams params = ReadRobotParams(models + "/three_link_arm.yaml", arm, arm);
  CompareEngines("three_link_arm.urdf, 20 s", arm, params.setup, params.run);
  FreeSwing("7-joint chain, free, 20 s", bench::SerialChain(7));
  StudyRate(arm, params, samples);
  return 0;
}
