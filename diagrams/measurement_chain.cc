#include "diagrams/measurement_chain.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace blocksim {

SensorOptions SensorOptions::Ideal(int num_joints) {
  SensorOptions s;
  s.counts_per_revolution = Vector::Constant(num_joints, 40864);
  s.velocity_cutoff_hz = Vector::Constant(num_joints, 50);
  return s;
}

const std::vector<SensorEffect>& SensorEffects() {
  static const std::vector<SensorEffect> effects = {
      {"encoders", &SensorOptions::encoders, "q through the rotary encoders"},
      {"velocity", &SensorOptions::velocity_estimate, "q-dot estimated from the measured angle"},
      {"current", &SensorOptions::current_measurement, "i with noise through the ADC"},
      {"delay", &SensorOptions::computation_delay, "one sample of computation delay"},
      {"output", &SensorOptions::output_stage, "the DAC, amplifier gain and limit"}};
  return effects;
}

bool SensorOptions::any() const {
  for (const SensorEffect& e : SensorEffects())
    if (this->*e.flag) return true;
  return false;
}

SensorOptions SensorOptions::Realistic(int num_joints) {
  SensorOptions s = Ideal(num_joints);
  for (const SensorEffect& e : SensorEffects()) s.*e.flag = true;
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
    bool found = false;
    for (const SensorEffect& e : SensorEffects()) {
      if (effect == e.name) {
        s.*e.flag = true;
        found = true;
      }
    }
    if (!found) {
      std::string valid;
      for (const SensorEffect& e : SensorEffects()) valid += std::string(", ") + e.name;
      throw std::invalid_argument("unknown sensors '" + name +
                                  "' (valid: ideal, realistic, or a comma-separated list of" +
                                  valid.substr(1) + ")");
    }
    begin = end + 1;
  }
  return s;
}

SensorOptions SensorOptions::SwitchedTo(const std::string& name) const {
  const SensorOptions switches = ByName(name, static_cast<int>(counts_per_revolution.size()));
  SensorOptions s = *this;
  for (const SensorEffect& e : SensorEffects()) s.*e.flag = switches.*e.flag;
  return s;
}

std::string SensorOptions::EffectsName() const {
  std::string on;
  bool all = true;
  for (const SensorEffect& e : SensorEffects()) {
    if (this->*e.flag) on += (on.empty() ? "" : ",") + std::string(e.name);
    all = all && this->*e.flag;
  }
  return on.empty() ? "ideal" : all ? "realistic" : on;
}

void SensorOptions::Validate(int num_joints) const {
  CheckFields(*this, "SensorOptions", num_joints);
}

}  // namespace blocksim
