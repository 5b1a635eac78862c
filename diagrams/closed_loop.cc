#include "diagrams/closed_loop.h"

#include <cmath>
#include <sstream>

#include "blocks/primitives/adder.h"
#include "blocks/primitives/constant_source.h"
#include "blocks/primitives/multiplexer.h"
#include "blocks/primitives/zero_order_hold.h"
#include "diagrams/controllers.h"
#include "framework/context.h"
#include "framework/diagram_builder.h"

namespace blocksim {

std::vector<std::string> JointColumns(const std::vector<std::string>& stems, int num_joints) {
  std::vector<std::string> names;
  for (const auto& stem : stems) {
    for (int j = 1; j <= num_joints; ++j) names.push_back(stem + std::to_string(j));
  }
  return names;
}

ClosedLoop BuildClosedLoop(const std::string& name, ArmPlant plant_parts,
                           std::unique_ptr<Diagram> controller,
                           std::unique_ptr<JointTrajectory> reference,
                           std::unique_ptr<LeafSystem> disturbance, double period_s,
                           const ClosedLoopLogging& logging) {
  for (const auto& [field, period] :
       {std::pair{"estimates_log_period_s", logging.estimates_period_s},
        std::pair{"w2_log_period_s", logging.w2_period_s}}) {
    if (!(period >= 0)) {
      std::ostringstream msg;
      msg << "ExperimentOptions: " << field << " = " << period << ", must be >= 0 (0: not logged)";
      throw std::invalid_argument(msg.str());
    }
  }
  ClosedLoop loop;
  const int n = plant_parts.diagram->get_input_port("V").size();
  loop.num_joints = n;
  DiagramBuilder b(name);
  loop.reference = &b.AddSystem(std::move(reference));
  auto& ctrl = b.AddSystem(std::move(controller));
  loop.controller = &ctrl;
  auto& plant = b.AddSystem(std::move(plant_parts.diagram));
  loop.plant = std::move(plant_parts);
  auto& zoh = b.AddSystem<ZeroOrderHold>(period_s, n, "zoh");
  auto& volts = b.AddSystem<Adder>(std::vector<double>{1, 1}, n, "V_applied");
  const OutputPort& extra =
      disturbance ? b.AddSystem(std::move(disturbance)).get_output_port("y")
                  : b.AddSystem<ConstantSource>(Vector::Zero(n), "no_pulses").get_output_port("y");
  b.Connect(loop.reference->get_output_port("qd"), ctrl.get_input_port("qd"));
  b.Connect(loop.reference->get_output_port("qd_dot"), ctrl.get_input_port("qd_dot"));
  b.Connect(plant.get_output_port("q"), ctrl.get_input_port("q"));
  b.Connect(plant.get_output_port("qdot"), ctrl.get_input_port("qdot"));
  b.Connect(plant.get_output_port("i"), ctrl.get_input_port("i"));
  b.Connect(ctrl.get_output_port("V"), zoh.get_input_port("u"));
  b.Connect(zoh.get_output_port("y"), volts.get_input_port("u0"));
  b.Connect(extra, volts.get_input_port("u1"));
  b.Connect(volts.get_output_port("y"), plant.get_input_port("V"));

  if (!logging.record) {
    loop.diagram = b.Build();
    return loop;
  }
  // Loggers at every controller sample.
  auto& tracking = b.AddSystem<Multiplexer>(std::vector<int>(7, n), "tracking_signals");
  b.Connect(plant.get_output_port("q"), tracking.get_input_port("u0"));
  b.Connect(loop.reference->get_output_port("qd"), tracking.get_input_port("u1"));
  b.Connect(plant.get_output_port("qdot"), tracking.get_input_port("u2"));
  b.Connect(ctrl.get_output_port("V"), tracking.get_input_port("u3"));
  b.Connect(plant.get_output_port("i"), tracking.get_input_port("u4"));
  b.Connect(ctrl.get_output_port("chi"), tracking.get_input_port("u5"));
  b.Connect(ctrl.get_output_port("friction_hat"), tracking.get_input_port("u6"));
  loop.tracking_log = &b.AddSystem<LogSink>(
      JointColumns({"q", "qd", "dq", "V", "i", "chi", "Tf_hat"}, n), period_s, "tracking_log");
  b.Connect(tracking.get_output_port("y"), loop.tracking_log->get_input_port("u"));

  if (logging.estimates_period_s > 0) {
    const std::vector<std::string>& names = EstimateOutputNames();
    const std::vector<std::string> per_joint(names.begin(), names.end() - 1);  // all but W2
    auto& estimates =
        b.AddSystem<Multiplexer>(std::vector<int>(per_joint.size(), n), "estimate_signals");
    for (std::size_t k = 0; k < per_joint.size(); ++k) {
      b.Connect(ctrl.get_output_port(per_joint[k]),
                estimates.get_input_port("u" + std::to_string(k)));
    }
    loop.estimates_log = &b.AddSystem<LogSink>(JointColumns(per_joint, n),
                                               logging.estimates_period_s, "estimates_log");
    b.Connect(estimates.get_output_port("y"), loop.estimates_log->get_input_port("u"));
  }
  if (logging.w2_period_s > 0) {
    const int rules = ctrl.get_output_port("W2").size() / n;
    std::vector<std::string> w2_names;
    for (int j = 1; j <= n; ++j)
      for (int r = 0; r < rules; ++r)
        w2_names.push_back("W2_" + std::to_string(j) + "_" + std::to_string(r));
    loop.w2_log = &b.AddSystem<LogSink>(w2_names, logging.w2_period_s, "w2_log");
    b.Connect(ctrl.get_output_port("W2"), loop.w2_log->get_input_port("u"));
  }
  loop.diagram = b.Build();
  return loop;
}

ClosedLoopRun RunClosedLoop(const ClosedLoop& loop, const ClosedLoopStart& start, double duration_s,
                            const Divergence& divergence, const SimulatorConfig& simulator) {
  const int n = loop.num_joints;
  auto context = loop.diagram->CreateDefaultContext();
  context->set_time(start.time_s);
  loop.plant.SetState(*context, start.q, start.qdot, start.current);

  Simulator sim(*loop.diagram, std::move(context), simulator);
  const LeafSystem& arm = *loop.plant.arm;
  Vector qd(n), qd_dot(n);  // the reference at each event, without allocating
  sim.set_monitor([&](const Context& c) {
    const auto x = c.continuous_state(arm);
    loop.reference->Eval(c.time(), VectorRef(qd.data(), n), VectorRef(qd_dot.data(), n));
    for (int j = 0; j < n; ++j) {
      const double error = std::abs(x[j] - qd[j]), speed = std::abs(x[n + j]);
      const bool far = c.time() >= 0 && error > divergence.error_rad;
      if (!far && !(speed > divergence.speed_rad_s)) continue;  // the every-sample path
      std::ostringstream why;
      why.precision(6);
      why << "diverged at t = " << c.time() << " s: ";
      if (far) {
        why << "|q" << j + 1 << " - qd" << j + 1 << "| = " << error << " rad > "
            << divergence.error_rad;
      } else {
        why << "|dq" << j + 1 << "| = " << speed << " rad/s > " << divergence.speed_rad_s;
      }
      throw SimulationError(why.str(), c.time());
    }
  });

  ClosedLoopRun r;
  r.stop_time_s = duration_s;
  try {
    sim.AdvanceTo(duration_s);
  } catch (const SimulationError& error) {
    r.diverged = true;
    r.stop_time_s = error.t;
    r.stop_reason = error.what();
  }
  Context& c = sim.get_mutable_context();
  if (loop.tracking_log) r.tracking = loop.tracking_log->TakeLog(c);
  if (loop.estimates_log) r.estimates = loop.estimates_log->TakeLog(c);
  if (loop.w2_log) r.w2 = loop.w2_log->TakeLog(c);
  // RMS over the samples t_k ∈ [0, T) that were reached.
  Vector sum = Vector::Zero(n);
  r.max_abs_error_rad = Vector::Zero(n);
  std::size_t count = 0;
  for (std::size_t k = 0; k < r.tracking.num_samples(); ++k) {
    const double t = r.tracking.times[k];
    if (t < 0 || t >= duration_s) continue;
    for (int j = 0; j < n; ++j) {
      const double err = r.tracking.value(k, j) - r.tracking.value(k, n + j);
      sum[j] += err * err;
      r.max_abs_error_rad[j] = std::max(r.max_abs_error_rad[j], std::abs(err));
    }
    ++count;
  }
  r.rms_rad =
      count > 0 ? Vector((sum / static_cast<double>(count)).cwiseSqrt()) : Vector(Vector::Zero(n));
  r.integrator = sim.integrator_stats();
  return r;
}

}  // namespace blocksim
