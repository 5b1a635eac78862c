// Compose your own diagram: a mass-spring-damper under sampled PID control, built from
// blocksim's primitives only. Simulates 10 s, writes the log as CSV and the diagram as DOT
// (and PNG when Graphviz's `dot` is installed).
//
//   r ─►(+)─e─► Kp ──────►(+)─► ZOH 10 ms ─F─► plant ─► x
//        ▲ −    └► ∫ ► Ki ─►▲ ▲ −Kd·v
//        └──────────── x ───┘ └──── v
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "blocks/primitives/adder.h"
#include "blocks/primitives/constant_source.h"
#include "blocks/primitives/gain.h"
#include "blocks/primitives/integrator.h"
#include "blocks/primitives/log_sink.h"
#include "blocks/primitives/multiplexer.h"
#include "blocks/primitives/zero_order_hold.h"
#include "examples/common/command_line.h"
#include "examples/common/external_tools.h"
#include "examples/common/text_output.h"
#include "framework/diagram_builder.h"
#include "framework/simulator.h"

using namespace blocksim;

namespace {

const double kMass = 1.0, kStiffness = 4.0, kDamping = 0.4;  // [kg], [N/m], [N s/m]
const double kKp = 20.0, kKi = 10.0, kKd = 6.0;              // PID gains
const double kSampleS = 0.01;                                // controller period

struct Plant {
  const Integrator& position;
  const Integrator& velocity;
  const InputPort& force;
};

// The plant: m ẍ = F − k x − c v, as two integrators and a weighted sum.
Plant AddPlant(DiagramBuilder& builder) {
  auto& velocity = builder.AddSystem<Integrator>(1, "velocity");
  auto& position = builder.AddSystem<Integrator>(1, "position");
  auto& spring = builder.AddSystem<Gain>(kStiffness, 1, "spring");
  auto& damper = builder.AddSystem<Gain>(kDamping, 1, "damper");
  auto& forces = builder.AddSystem<Adder>(std::vector<double>{1, -1, -1}, 1, "forces");
  auto& inverse_mass = builder.AddSystem<Gain>(1.0 / kMass, 1, "inverse_mass");
  builder.Connect(velocity.get_output_port("y"), position.get_input_port("u"));
  builder.Connect(position.get_output_port("y"), spring.get_input_port("u"));
  builder.Connect(velocity.get_output_port("y"), damper.get_input_port("u"));
  builder.Connect(spring.get_output_port("y"), forces.get_input_port("u1"));
  builder.Connect(damper.get_output_port("y"), forces.get_input_port("u2"));
  builder.Connect(forces.get_output_port("y"), inverse_mass.get_input_port("u"));
  builder.Connect(inverse_mass.get_output_port("y"), velocity.get_input_port("u"));
  return {position, velocity, forces.get_input_port("u0")};
}

// The controller: PID on the error, derivative on the measured velocity, held by a ZOH; returns
// the held force.
const OutputPort& AddController(DiagramBuilder& builder, const Plant& plant) {
  auto& reference = builder.AddSystem<ConstantSource>(Vector::Ones(1), "reference");
  auto& error = builder.AddSystem<Adder>(std::vector<double>{1, -1}, 1, "error");
  auto& proportional = builder.AddSystem<Gain>(kKp, 1, "kp");
  auto& error_integral = builder.AddSystem<Integrator>(1, "error_integral");
  auto& integral = builder.AddSystem<Gain>(kKi, 1, "ki");
  auto& derivative = builder.AddSystem<Gain>(-kKd, 1, "kd");
  auto& pid = builder.AddSystem<Adder>(std::vector<double>{1, 1, 1}, 1, "pid");
  auto& hold = builder.AddSystem<ZeroOrderHold>(kSampleS, 1, "zoh");
  builder.Connect(reference.get_output_port("y"), error.get_input_port("u0"));
  builder.Connect(plant.position.get_output_port("y"), error.get_input_port("u1"));
  builder.Connect(error.get_output_port("y"), proportional.get_input_port("u"));
  builder.Connect(error.get_output_port("y"), error_integral.get_input_port("u"));
  builder.Connect(error_integral.get_output_port("y"), integral.get_input_port("u"));
  builder.Connect(plant.velocity.get_output_port("y"), derivative.get_input_port("u"));
  builder.Connect(proportional.get_output_port("y"), pid.get_input_port("u0"));
  builder.Connect(integral.get_output_port("y"), pid.get_input_port("u1"));
  builder.Connect(derivative.get_output_port("y"), pid.get_input_port("u2"));
  builder.Connect(pid.get_output_port("y"), hold.get_input_port("u"));
  builder.Connect(hold.get_output_port("y"), plant.force);
  return hold.get_output_port("y");
}

// Logging: position, velocity and force at the controller's rate.
const LogSink& AddLog(DiagramBuilder& builder, const Plant& plant, const OutputPort& force) {
  auto& signals = builder.AddSystem<Multiplexer>(std::vector<int>{1, 1, 1}, "signals");
  auto& log = builder.AddSystem<LogSink>(std::vector<std::string>{"x", "v", "F"}, kSampleS, "log");
  builder.Connect(plant.position.get_output_port("y"), signals.get_input_port("u0"));
  builder.Connect(plant.velocity.get_output_port("y"), signals.get_input_port("u1"));
  builder.Connect(force, signals.get_input_port("u2"));
  builder.Connect(signals.get_output_port("y"), log.get_input_port("u"));
  return log;
}

}  // namespace

int main(int argc, char** argv) {
  CommandLine app(
      "blocksim example: PID control of a mass-spring-damper, composed from primitives");
  std::string out_dir = "out/custom_diagram";
  double t_final = 10.0;
  app.Add("--out", out_dir, "output folder").ShowDefault();
  app.Add("--duration", t_final, "simulated time [s]").ShowDefault().Check(cli::kPositive);
  if (const auto exit_code = app.Parse(argc, argv)) return *exit_code;

  DiagramBuilder builder("pid_mass_spring_damper");
  const Plant plant = AddPlant(builder);
  const LogSink& log = AddLog(builder, plant, AddController(builder, plant));
  std::unique_ptr<Diagram> diagram;
  try {
    diagram = builder.Build();
    std::filesystem::create_directories(out_dir);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }

  Simulator simulator(*diagram);  // RK4 at 10 kHz, stopping on every 10 ms sample
  simulator.AdvanceTo(t_final);

  const Log& samples = log.GetLog(simulator.get_context());
  double peak = 0;
  for (std::size_t k = 0; k < samples.num_samples(); ++k) peak = std::max(peak, samples.value(k, 0));
  const double x_end = simulator.get_context().continuous_state(plant.position)[0];
  std::printf("simulated %.1f s: x(end) = %.6f m (reference 1), overshoot %.1f %%\n", t_final, x_end,
              100.0 * (peak - 1.0));
  std::printf("integrator: %lld steps, %lld derivative evaluations; %lld controller samples\n",
              static_cast<long long>(simulator.integrator_stats().steps),
              static_cast<long long>(simulator.integrator_stats().derivative_evaluations),
              static_cast<long long>(simulator.num_event_times()));

  const std::string csv = out_dir + "/log.csv", dot = out_dir + "/diagram.dot";
  WriteCsv(csv, {&samples});
  WriteFileAtomically(dot, diagram->GetGraphvizString());
  std::printf("wrote %s and %s\n", csv.c_str(), dot.c_str());
  if (HaveCommand("dot")) {
    const std::string png = out_dir + "/diagram.png";
    if (std::system(("dot -Tpng '" + dot + "' -o '" + png + "' 2>/dev/null").c_str()) == 0)
      std::printf("wrote %s\n", png.c_str());
  }
  return 0;
}
