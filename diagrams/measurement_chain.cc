#include "diagrams/measurement_chain.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "blocks/actuators/per_joint.h"

namespace blocksim {

SensorOptions SensorOptions::Ideal(int num_joints) {
  SensorOptions s;
  s.counts_per_revolution = Vector::Constant(num_joints, 40864);
  s.velocity_cutoff_hz = Vector::Constant(num_joints, 50);
  return s;
}

SensorOptions SensorOptions::Realistic(int num_joints) {
  SensorOptions s = Ideal(num_joints);
  s.encoders = s.velocity_estimate = s.current_measurement = s.computation_delay = s.output_stage =
      true;
  return s;
}

SensorOptions SensorOptions::ByName(const std::string& name, int num_joints) {
  if (name == "ideal") return Ideal(num_joints);
  if (name == "realistic") return Realistic(num_joints);
  // A comma-separated list of effects, each switched on alone or together.
  SensorOptions s = Ideal(num_joints);
  std::size_t begin = 0;
  while (begin <= name.size()) {
    const std::size_t end = std::min(name.find(',', begin), name.size());
    const std::string effect = name.substr(begin, end - begin);
    bool* flag = effect == "encoders"   ? &s.encoders
                 : effect == "velocity" ? &s.velocity_estimate
                 : effect == "current"  ? &s.current_measurement
                 : effect == "delay"    ? &s.computation_delay
                 : effect == "output"   ? &s.output_stage
                                        : nullptr;
    if (!flag) {
      throw std::invalid_argument(
          "unknown sensors '" + name +
          "' (valid: ideal, realistic, or a comma-separated list of encoders, "
          "velocity, current, delay, output)");
    }
    *flag = true;
    begin = end + 1;
  }
  return s;
}

void SensorOptions::Validate(int num_joints) const {
  const std::string who = "SensorOptions";
  auto fail = [&](const std::string& field, double value, const char* rule) {
    throw std::invalid_argument(who + ": " + field + " = " + FormatNumber(value) + ", must be " +
                                rule);
  };
  if (encoders)
    CheckPerJoint(who, "counts_per_revolution", counts_per_revolution, num_joints, Positive, "> 0");
  if (velocity_estimate)
    CheckPerJoint(who, "velocity_cutoff_hz", velocity_cutoff_hz, num_joints, Positive, "> 0");
  if (current_measurement) {
    if (!(current_range_a > 0) || !std::isfinite(current_range_a))
      fail("current_range_a", current_range_a, "> 0");
    if (!(current_noise_a >= 0) || !std::isfinite(current_noise_a))
      fail("current_noise_a", current_noise_a, ">= 0 and finite");
    if (adc_bits < 1 || adc_bits > 32) fail("adc_bits", adc_bits, "between 1 and 32");
  }
  if (output_stage) {
    if (dac_bits < 1 || dac_bits > 32) fail("dac_bits", dac_bits, "between 1 and 32");
    if (!(dac_range_v > 0) || !std::isfinite(dac_range_v)) fail("dac_range_v", dac_range_v, "> 0");
    if (!(amplifier_gain > 0) || !std::isfinite(amplifier_gain))
      fail("amplifier_gain", amplifier_gain, "> 0");
    if (!(amplifier_limit_v > 0) || !std::isfinite(amplifier_limit_v))
      fail("amplifier_limit_v", amplifier_limit_v, "> 0");
  }
}

}  // namespace blocksim
