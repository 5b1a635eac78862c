#include "diagrams/closed_loop.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "blocks/primitives/adder.h"
#include "blocks/primitives/constant_source.h"
#include "blocks/primitives/discrete_time_delay.h"
#include "blocks/primitives/gain.h"
#include "blocks/primitives/multiplexer.h"
#include "blocks/primitives/quantizer.h"
#include "blocks/primitives/random_source.h"
#include "blocks/primitives/saturation.h"
#include "blocks/primitives/zero_order_hold.h"
#include "blocks/sensors/rotary_encoder.h"
#include "blocks/sensors/velocity_estimator.h"
#include "diagrams/controllers.h"
#include "framework/context.h"
#include "framework/diagram_builder.h"
#include "framework/format.h"

namespace blocksim {

std::vector<std::string> JointColumns(const std::vector<std::string>& stems, int num_joints) {
  std::vector<std::string> names;
  for (const auto& stem : stems) {
    for (int j = 1; j <= num_joints; ++j) names.push_back(stem + std::to_string(j));
  }
  return names;
}

namespace {

// What the controller reads (measured q, q̇, i) and what drives the plant's voltage: the plant's
// own ports, or the measurement and actuation chain's (measurement_chain.h). All effects off
// wires exactly what CONTROL.md describes: the plant's outputs and a ZOH.
struct Chain {
  const OutputPort *q, *qdot, *i;  // to the controller
  const InputPort* command = nullptr;        // the controller's V goes here
  const OutputPort* held = nullptr;          // the held voltage, before the disturbance
  const DiscreteTimeDelay* delay = nullptr;  // the computation delay, if any
};

Chain WireChain(DiagramBuilder& b, const System& plant, const SensorOptions& s, double period_s,
                int n) {
  Chain c{&plant.get_output_port("q"), &plant.get_output_port("qdot"), &plant.get_output_port("i")};
  if (s.encoders && s.quantize) {
    auto& encoder = b.AddSystem<RotaryEncoder>(s.counts_per_revolution, "encoder");
    b.Connect(*c.q, encoder.get_input_port("q"));
    c.q = &encoder.get_output_port("y");
  }
  if (s.velocity_estimate) {
    auto& estimator =
        b.AddSystem<VelocityEstimator>(period_s, s.velocity_cutoff_hz, "velocity_estimator");
    b.Connect(*c.q, estimator.get_input_port("q"));
    c.qdot = &estimator.get_output_port("qdot");
  }
  if (s.current_measurement) {
    RandomParams noise;
    noise.stddev = s.current_noise_a;
    auto& source = b.AddSystem<RandomSource>(noise, period_s, n, 0.0, "current_noise");
    auto& noisy = b.AddSystem<Adder>(std::vector<double>{1, 1}, n, "current_sensor");
    auto& range = b.AddSystem<Saturation>(Vector::Constant(n, -s.current_range_a),
                                          Vector::Constant(n, s.current_range_a), "adc_range");
    b.Connect(*c.i, noisy.get_input_port("u0"));
    b.Connect(source.get_output_port("y"), noisy.get_input_port("u1"));
    b.Connect(noisy.get_output_port("y"), range.get_input_port("u"));
    c.i = &range.get_output_port("y");
    if (s.quantize) {
      auto& adc = b.AddSystem<Quantizer>(n, 2 * s.current_range_a / std::ldexp(1.0, s.adc_bits),
                                         0.0, "adc");
      b.Connect(*c.i, adc.get_input_port("u"));
      c.i = &adc.get_output_port("y");
    }
  }
  // The hold: a ZOH, or one more sample of delay (V computed at t_k acts from t_k+1).
  if (s.computation_delay) {
    auto& delay = b.AddSystem<DiscreteTimeDelay>(period_s, 1, n, "computation_delay");
    c.command = &delay.get_input_port("u");
    c.held = &delay.get_output_port("y");
    c.delay = &delay;
  } else {
    auto& zoh = b.AddSystem<ZeroOrderHold>(period_s, n, "zoh");
    c.command = &zoh.get_input_port("u");
    c.held = &zoh.get_output_port("y");
  }
  if (s.output_stage) {  // the DAC and the amplifier, ahead of the hold
    auto& to_dac = b.AddSystem<Gain>(1.0 / s.amplifier_gain, n, "dac_command");
    auto& dac_range = b.AddSystem<Saturation>(Vector::Constant(n, -s.dac_range_v),
                                              Vector::Constant(n, s.dac_range_v), "dac_range");
    auto& amplifier = b.AddSystem<Gain>(s.amplifier_gain, n, "amplifier");
    auto& limit =
        b.AddSystem<Saturation>(Vector::Constant(n, -s.amplifier_limit_v),
                                Vector::Constant(n, s.amplifier_limit_v), "amplifier_limit");
    b.Connect(to_dac.get_output_port("y"), dac_range.get_input_port("u"));
    const OutputPort* dac_out = &dac_range.get_output_port("y");
    if (s.quantize) {
      auto& dac =
          b.AddSystem<Quantizer>(n, 2 * s.dac_range_v / std::ldexp(1.0, s.dac_bits), 0.0, "dac");
      b.Connect(*dac_out, dac.get_input_port("u"));
      dac_out = &dac.get_output_port("y");
    }
    b.Connect(*dac_out, amplifier.get_input_port("u"));
    b.Connect(amplifier.get_output_port("y"), limit.get_input_port("u"));
    b.Connect(limit.get_output_port("y"), *c.command);
    c.command = &to_dac.get_input_port("u");
  }
  return c;
}

}  // namespace

const std::vector<LoggedSignal>& TrackingSignals() {
  static const std::vector<LoggedSignal> signals{
      {"q", SignalSource::kPlant, "q"},
      {"qd", SignalSource::kReference, "qd"},
      {"dq", SignalSource::kPlant, "qdot"},
      {"V", SignalSource::kController, "V"},
      {"i", SignalSource::kPlant, "i"},
      {"chi", SignalSource::kController, "chi"},
      {"Tf_hat", SignalSource::kController, "friction_hat"},
  };
  return signals;
}

namespace {

// Loggers at every controller sample: the tracking signals, the estimates and the fuzzy weights
// (each of the last two only with a period > 0).
void AddLoggers(DiagramBuilder& b, ClosedLoop& loop, const System& plant, const System& ctrl,
                const ClosedLoopLogging& logging, double period_s) {
  const int n = loop.num_joints;
  const std::vector<LoggedSignal>& signals = TrackingSignals();
  auto& tracking =
      b.AddSystem<Multiplexer>(std::vector<int>(signals.size(), n), "tracking_signals");
  auto source_of = [&](SignalSource source) -> const System& {
    switch (source) {
      case SignalSource::kPlant:
        return plant;
      case SignalSource::kReference:
        return *loop.reference;
      case SignalSource::kController:
        break;
    }
    return ctrl;
  };
  std::vector<std::string> stems;
  for (std::size_t k = 0; k < signals.size(); ++k) {
    const OutputPort& out = source_of(signals[k].source).get_output_port(signals[k].port);
    b.Connect(out, tracking.get_input_port("u" + std::to_string(k)));
    stems.push_back(signals[k].stem);
  }
  loop.tracking_log = &b.AddSystem<LogSink>(JointColumns(stems, n), period_s, "tracking_log");
  b.Connect(tracking.get_output_port("y"), loop.tracking_log->get_input_port("u"));

  if (logging.estimates_period_s > 0) {
    std::vector<std::string> per_joint;
    for (const EstimateOutput& e : EstimateOutputs()) per_joint.push_back(e.port);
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
}

}  // namespace

ClosedLoop BuildClosedLoop(const std::string& name, ArmPlant plant_parts,
                           std::unique_ptr<Diagram> controller,
                           std::shared_ptr<JointTrajectory> reference,
                           std::unique_ptr<LeafSystem> disturbance, double period_s,
                           const ClosedLoopLogging& logging, const SensorOptions& sensors) {
  CheckFields(logging, "ClosedLoopLogging", -1);
  ClosedLoop loop;
  const int n = plant_parts.diagram->get_input_port("V").size();
  loop.num_joints = n;
  if (sensors.any()) sensors.Validate(n);  // all off: no chain, its values unused
  DiagramBuilder b(name);
  loop.reference = &b.AddSystem(std::move(reference));
  auto& ctrl = b.AddSystem(std::move(controller));
  loop.controller = &ctrl;
  auto& plant = b.AddSystem(std::move(plant_parts.diagram));
  loop.plant = std::move(plant_parts);
  const Chain chain = WireChain(b, plant, sensors, period_s, n);
  loop.computation_delay = chain.delay;
  loop.held_voltage = chain.held;
  auto& volts = b.AddSystem<Adder>(std::vector<double>{1, 1}, n, "V_applied");
  const OutputPort& extra =
      disturbance ? b.AddSystem(std::move(disturbance)).get_output_port("y")
                  : b.AddSystem<ConstantSource>(Vector::Zero(n), "no_pulses").get_output_port("y");
  b.Connect(loop.reference->get_output_port("qd"), ctrl.get_input_port("qd"));
  b.Connect(loop.reference->get_output_port("qd_dot"), ctrl.get_input_port("qd_dot"));
  b.Connect(*chain.q, ctrl.get_input_port("q"));
  b.Connect(*chain.qdot, ctrl.get_input_port("qdot"));
  b.Connect(*chain.i, ctrl.get_input_port("i"));
  b.Connect(ctrl.get_output_port("V"), *chain.command);
  b.Connect(*chain.held, volts.get_input_port("u0"));
  b.Connect(extra, volts.get_input_port("u1"));
  b.Connect(volts.get_output_port("y"), plant.get_input_port("V"));

  if (logging.record) AddLoggers(b, loop, plant, ctrl, logging, period_s);
  loop.diagram = b.Build();
  return loop;
}

void CheckRunSettings(const std::string& who, double preroll_s, double duration_s,
                      const Divergence& divergence) {
  auto require = [&](bool ok, const std::string& field, double value, const char* rule) {
    if (!ok)
      throw std::invalid_argument(who + "." + field + " = " + FormatNumber(value) + ", must be " +
                                  rule);
  };
  require(std::isfinite(preroll_s) && preroll_s >= 0, "preroll_s", preroll_s, ">= 0 and finite");
  require(std::isfinite(duration_s) && duration_s > 0, "duration_s", duration_s, "> 0 and finite");
  require(divergence.error_rad >= 0, "divergence error_rad", divergence.error_rad, ">= 0");
  require(divergence.speed_rad_s >= 0, "divergence speed_rad_s", divergence.speed_rad_s, ">= 0");
}

std::unique_ptr<Context> StartContext(const ClosedLoop& loop, const ClosedLoopStart& start) {
  auto context = loop.diagram->CreateDefaultContext();
  context->set_time(start.time_s);
  context->SetRandomSeed(start.random_seed);
  loop.plant.SetState(*context, start.q, start.qdot, start.current);
  if (loop.computation_delay) {
    const DcMotorParams& motor = loop.plant.motor->params();
    const Vector held =
        motor.resistance_ohm.cwiseProduct(start.current) +
        motor.back_emf_constant.cwiseProduct(motor.gear_ratio).cwiseProduct(start.qdot);
    context->SetDiscreteState(*loop.computation_delay, held.replicate(2, 1));
  }
  return context;
}

std::string DivergenceAt(const ClosedLoop& loop, const Context& c, const Divergence& divergence,
                         VectorRef qd, VectorRef qd_dot) {
  const int n = loop.num_joints;
  const auto x = c.continuous_state(*loop.plant.arm);
  loop.reference->Eval(c.time(), qd, qd_dot);
  for (int j = 0; j < n; ++j) {
    const double error = std::abs(x[j] - qd[j]), speed = std::abs(x[n + j]);
    const bool far = c.time() >= 0 && error > divergence.error_rad;
    if (!far && !(speed > divergence.speed_rad_s)) continue;  // the every-sample path
    std::ostringstream why;
    why.precision(6);
    why << "diverged at t = " << c.time() << " s: ";
    if (far) {
      why << "|q" << j + 1 << " - qd" << j + 1 << "| = " << error << " rad > " << divergence.error_rad;
    } else {
      why << "|dq" << j + 1 << "| = " << speed << " rad/s > " << divergence.speed_rad_s;
    }
    return why.str();
  }
  return {};
}

ClosedLoopRun RunClosedLoop(const ClosedLoop& loop, const ClosedLoopStart& start, double duration_s,
                            const Divergence& divergence, const SimulatorConfig& simulator) {
  const int n = loop.num_joints;
  Simulator sim(*loop.diagram, StartContext(loop, start), simulator);
  Vector qd(n), qd_dot(n);  // the reference at each event, without allocating
  sim.set_monitor([&](const Context& c) {
    std::string why = DivergenceAt(loop, c, divergence, VectorRef(qd.data(), n), VectorRef(qd_dot.data(), n));
    if (!why.empty()) throw SimulationError(std::move(why), c.time());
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
  // RMS over the samples t_k ∈ [0, T) that were reached, of q − qd.
  Vector sum = Vector::Zero(n);
  const int q1 = r.tracking.num_samples() ? r.tracking.ColumnIndex("q1") : 0;
  const int qd1 = r.tracking.num_samples() ? r.tracking.ColumnIndex("qd1") : 0;
  r.max_abs_error_rad = Vector::Zero(n);
  std::size_t count = 0;
  for (std::size_t k = 0; k < r.tracking.num_samples(); ++k) {
    const double t = r.tracking.times[k];
    if (t < 0 || t >= duration_s) continue;
    for (int j = 0; j < n; ++j) {
      const double err = r.tracking.value(k, q1 + j) - r.tracking.value(k, qd1 + j);
      sum[j] += err * err;
      r.max_abs_error_rad[j] = std::max(r.max_abs_error_rad[j], std::abs(err));
    }
    ++count;
  }
  // A run stopped before t = 0 has no RMS: NaN, not the 0 of a perfect run.
  r.rms_samples = static_cast<std::int64_t>(count);
  r.rms_rad = count > 0 ? Vector((sum / static_cast<double>(count)).cwiseSqrt())
                        : Vector(Vector::Constant(n, std::numeric_limits<double>::quiet_NaN()));
  r.integrator = sim.integrator_stats();
  return r;
}

}  // namespace blocksim
