// The Scorbot plant alone under a constant (optionally pulsed) voltage, starting at rest with
// the holding current of its initial pose. Writes a CSV log of q, q̇ and the currents.
//   build/examples/open_loop_plant --voltage 43,10 --pulse 2,0.2 --duration 2
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "blocks/primitives/adder.h"
#include "blocks/primitives/constant_source.h"
#include "blocks/primitives/log_sink.h"
#include "blocks/primitives/multiplexer.h"
#include "blocks/primitives/pulse.h"
#include "diagrams/scorbot_plant.h"
#include "examples/common/command_line.h"
#include "framework/diagram_builder.h"
#include "framework/simulator.h"

using namespace blocksim;

int main(int argc, char** argv) {
  CommandLine app("blocksim example: the Scorbot plant open loop");
  std::vector<double> voltage, pulse{0, 0}, q0{0, 0};
  double duration = 1.0;
  std::string out_dir = "out/open_loop_plant", plant_name = "simbody", integrator = "rk4";
  app.Add("--voltage", voltage, "constant terminal voltage V1,V2 [V] (default: holding voltage)")
      .List(',')
      .Count(2)
      .Check(cli::kFinite);
  app.Add("--pulse", pulse, "pulse amplitude V1,V2 [V] added at 0.5 s for 0.2 s")
      .List(',')
      .Count(2)
      .Check(cli::kFinite);
  app.Add("--q0", q0, "initial joint angles q1,q2 [rad]").List(',').Count(2).Check(cli::kFinite);
  app.Add("--duration", duration, "simulated time [s]").Check(cli::kPositive);
  app.Add("--plant", plant_name, "arm model: " + JoinNames(ArmBackendNames())).ShowDefault();
  app.Add("--integrator", integrator, JoinNames(IntegrationSchemeNames())).ShowDefault();
  app.Add("--out", out_dir, "output folder").ShowDefault();
  if (const auto exit_code = app.Parse(argc, argv)) return *exit_code;

  try {
    const ScorbotParams params = ScorbotParams::Paper();
    const Eigen::Vector2d q_start(q0[0], q0[1]);
    const Eigen::Vector2d i_hold = params.HoldingCurrent(q_start);
    const Vector v_const = voltage.empty()
                               ? Vector(params.motor.resistance_ohm.cwiseProduct(Vector(i_hold)))
                               : Vector(Eigen::Vector2d(voltage[0], voltage[1]));
    SimulatorConfig config;
    config.scheme = ParseIntegrationScheme(integrator);

    DiagramBuilder b("open_loop");
    ArmPlant scorbot = MakeScorbotPlant(params, ParseArmBackend(plant_name));
    auto& plant = b.AddSystem(std::move(scorbot.diagram));
    auto& source = b.AddSystem<ConstantSource>(v_const, "voltage");
    auto& bump = b.AddSystem<Pulse>(Eigen::Vector2d(pulse[0], pulse[1]), 0.5, 0.2, 1e9, 1, "pulse");
    auto& volts = b.AddSystem<Adder>(std::vector<double>{1, 1}, 2, "V");
    auto& signals = b.AddSystem<Multiplexer>(std::vector<int>{2, 2, 2, 2}, "signals");
    auto& log = b.AddSystem<LogSink>(
        std::vector<std::string>{"q1", "q2", "dq1", "dq2", "i1", "i2", "V1", "V2"}, 1e-3, "log");
    b.Connect(source.get_output_port("y"), volts.get_input_port("u0"));
    b.Connect(bump.get_output_port("y"), volts.get_input_port("u1"));
    b.Connect(volts.get_output_port("y"), plant.get_input_port("V"));
    b.Connect(plant.get_output_port("q"), signals.get_input_port("u0"));
    b.Connect(plant.get_output_port("qdot"), signals.get_input_port("u1"));
    b.Connect(plant.get_output_port("i"), signals.get_input_port("u2"));
    b.Connect(volts.get_output_port("y"), signals.get_input_port("u3"));
    b.Connect(signals.get_output_port("y"), log.get_input_port("u"));
    auto diagram = b.Build();

    Simulator sim(*diagram, config);
    scorbot.SetState(sim.get_mutable_context(), q_start, Eigen::Vector2d::Zero(), i_hold);
    sim.AdvanceTo(duration);

    std::filesystem::create_directories(out_dir);
    const std::string csv = out_dir + "/open_loop.csv";
    WriteCsv(csv, {&log.GetLog(sim.get_context())});
    const Vector x = sim.get_context().continuous_state(*scorbot.arm);
    std::printf("after %.3f s: q = (%.6f, %.6f) rad, qdot = (%.6f, %.6f) rad/s\n", duration, x[0],
                x[1], x[2], x[3]);
    std::printf("%lld derivative evaluations; wrote %s\n",
                static_cast<long long>(sim.integrator_stats().derivative_evaluations), csv.c_str());
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
