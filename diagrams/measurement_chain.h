#pragma once
// The measurement and actuation chain of the paper's experiment (a MATLAB real-time target on a
// Humusoft MF624 board at 1 kHz), between the plant and the controller; each effect on its own.
//
//   plant.q ──[encoder]──► q_meas ──► controller.q          [velocity estimate] from q_meas
//   plant.i ──(+ noise)──[ADC]──► controller.i                 ► controller.qdot
//   controller.V ──[DAC, amplifier gain and limit]──[one sample of delay]──ZOH──► plant.V
//
// All off (SensorOptions::Ideal) is CONTROL.md exactly: the controller sees q, q̇ and i as they
// are and its voltage acts from the sample it was computed at.
#include <string>
#include <vector>

#include "framework/fields.h"
#include "framework/types.h"

namespace blocksim {

struct SensorOptions {
  /// q through a RotaryEncoder. Counts per revolution at the joint: the Scorbot ER-4u's
  /// published controller parameters give 10,216 counts per 90° at the shoulder and elbow, so
  /// 40,864 per revolution (Δ = 1.54e-4 rad).
  bool encoders = false;
  Vector counts_per_revolution;
  /// q̇ from the measured angle (VelocityEstimator: backward difference, first-order low-pass).
  /// The cut-off is our assumption (the paper gives none): 50 Hz, well above the 0.2 Hz sine.
  bool velocity_estimate = false;
  Vector velocity_cutoff_hz;
  /// i measured with Gaussian noise and an ADC. MF624: 14-bit ADC over ±10 V (Humusoft data
  /// sheet); the current sensor's scale (±10 V ↔ ±60 A, so the sine's 51 A fits) and its noise
  /// (σ = 20 mA, about 3 LSB) are our assumptions.
  bool current_measurement = false;
  double current_range_a = 60;
  double current_noise_a = 0.02;
  int adc_bits = 14;
  /// One sample of computation delay: the voltage computed from the samples at t_k acts from
  /// t_k+1.
  bool computation_delay = false;
  /// The output stage: MF624's 14-bit DAC over ±10 V (data sheet), then a servo amplifier of
  /// gain 6 V/V with a ±60 V limit (our assumption: the paper gives none; 6 × 10 V covers the
  /// 46 V that holds the model's arm horizontal).
  bool output_stage = false;
  int dac_bits = 14;
  double dac_range_v = 10;
  double amplifier_gain = 6;
  double amplifier_limit_v = 60;
  /// false: the encoders, the ADC and the DAC pass their input exactly. What loop analysis
  /// linearizes: a quantizer has no derivative (its output is flat between levels), and for a
  /// signal many steps wide its error is a bounded noise of ±Δ/2, not dynamics.
  bool quantize = true;

  /// Every effect off, every value above filled in: the controller sees the plant exactly
  /// (CONTROL.md).
  static SensorOptions Ideal(int num_joints = 2);
  /// Every effect on, with the values above.
  static SensorOptions Realistic(int num_joints = 2);
  /// "ideal", "realistic", or a comma-separated list of the effects to switch on
  /// (SensorEffects: encoders, velocity, current, delay, output). Anything else throws listing
  /// the valid names.
  static SensorOptions ByName(const std::string& name, int num_joints = 2);
  /// These values with the effects `name` says (as ByName) on and the others off.
  SensorOptions SwitchedTo(const std::string& name) const;
  /// The name ByName reads back to these switches: "ideal", "realistic" or a list.
  std::string EffectsName() const;
  /// Whether any effect is on.
  bool any() const;
  /// Throws naming the field and the value (Serialize's limits; one entry per joint where per
  /// joint), whether its effect is on or not.
  void Validate(int num_joints) const;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("encoders", encoders);
    a->Visit("counts_per_revolution", counts_per_revolution, "1/rev", Limits::Positive());
    a->Visit("velocity_estimate", velocity_estimate);
    a->Visit("velocity_cutoff_hz", velocity_cutoff_hz, "Hz", Limits::Positive());
    a->Visit("current_measurement", current_measurement);
    a->Visit("current_range_a", current_range_a, "A", Limits::Positive());
    a->Visit("current_noise_a", current_noise_a, "A", Limits::NonNegative());
    a->Visit("adc_bits", adc_bits, "bit", Limits::Between(1, 32));
    a->Visit("computation_delay", computation_delay);
    a->Visit("output_stage", output_stage);
    a->Visit("dac_bits", dac_bits, "bit", Limits::Between(1, 32));
    a->Visit("dac_range_v", dac_range_v, "V", Limits::Positive());
    a->Visit("amplifier_gain", amplifier_gain, "V/V", Limits::Positive());
    a->Visit("amplifier_limit_v", amplifier_limit_v, "V", Limits::Positive());
    a->Visit("quantize", quantize);
  }
};

/// The effects of the chain by the names `--sensors` takes, each with its switch and what it
/// models: the one list ByName, any() and the help texts read.
struct SensorEffect {
  const char* name;
  bool SensorOptions::*flag;
  const char* what;
};
const std::vector<SensorEffect>& SensorEffects();

}  // namespace blocksim
