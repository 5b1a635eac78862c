#pragma once
// Plant uncertainty for robustness studies: a distribution per physical parameter of the
// Scorbot plant (masses, lengths, payload, motor, deadzone, friction) or of a robot's (its links'
// masses and its actuators), sampled per joint from a seed. The controller keeps its nominal
// model: only the plant is perturbed.
//
//   PlantUncertainty u;
//   u.Set("friction_sigma0", Distribution::UniformPercent(20));
//   u.Validate(ScorbotParams::Paper());            // refuses what could be non-physical
//   SampledPlant s = u.Sample(ScorbotParams::Paper(), seed);
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "diagrams/scorbot_plant.h"

namespace blocksim {

struct Distribution {
  enum class Kind { kFixed, kUniformPercent, kUniform, kNormalPercent };
  Kind kind = Kind::kFixed;
  double a = 0;  // fixed: the value; uniform_percent: ±a %; uniform: low; normal_percent: σ in %
  double b = 0;  // uniform: high; normal_percent: truncated at ±b % (0: not truncated)

  static Distribution Fixed(double value) { return {Kind::kFixed, value, 0}; }
  static Distribution UniformPercent(double percent) { return {Kind::kUniformPercent, percent, 0}; }
  static Distribution Uniform(double low, double high) { return {Kind::kUniform, low, high}; }
  static Distribution NormalPercent(double sigma_percent, double truncate_percent = 0) {
    return {Kind::kNormalPercent, sigma_percent, truncate_percent};
  }
  /// Throws naming the field when a width is negative or not finite, or low > high.
  void Validate(const std::string& who) const;
  /// The values it can produce around `nominal` (±infinity for an untruncated normal).
  std::pair<double, double> Range(double nominal) const;
  /// A draw around `nominal` from the stream (framework/random.h).
  double Sample(double nominal, std::uint64_t stream) const;
  /// "uniform_percent 20", "normal_percent 5 truncate_percent 15", …: the study file's words.
  std::string Describe() const;
};

struct SampledPlant {
  ScorbotParams plant;
  std::vector<std::pair<std::string, double>> values;  // per uncertain parameter and joint
};

struct SampledRobotPlant {
  RobotPlantParams plant;
  std::vector<std::pair<std::string, double>> values;  // per uncertain parameter and joint
};

class PlantUncertainty {
 public:
  /// Every parameter that can be uncertain, in the order of the results' columns.
  static const std::vector<std::string>& ParameterNames();
  /// Throws listing the valid names for an unknown one, or naming a bad distribution.
  void Set(const std::string& parameter, const Distribution& distribution);
  bool empty() const { return entries_.empty(); }
  /// Refuses a distribution that can give a non-physical value around `nominal` (a negative
  /// mass, B_left above 0, …), saying which parameter, joint and value, and what would do.
  void Validate(const ScorbotParams& nominal) const;
  /// The same for a robot; link_length and payload_kg are refused (the paper's arm only).
  void Validate(const RobotPlantParams& nominal) const;
  /// The plant of sample `seed`: each uncertain parameter of each joint from its own stream.
  SampledPlant Sample(const ScorbotParams& nominal, std::uint64_t seed) const;
  /// A robot's: link_mass_j scales the mass and the inertia of the link joint j moves.
  SampledRobotPlant Sample(const RobotPlantParams& nominal, std::uint64_t seed) const;
  /// "parameter_j" (1-based joint) for each uncertain parameter and joint, as Sample's values.
  std::vector<std::string> ColumnNames(int num_joints) const;
  /// One line per uncertain parameter: "friction_sigma0: uniform_percent 20".
  std::string Describe() const;

 private:
  template <class Plant>
  void ValidateAround(Plant nominal) const;
  template <class Plant>
  std::vector<std::pair<std::string, double>> Perturb(Plant& plant, std::uint64_t seed) const;

  std::vector<std::pair<int, Distribution>> entries_;  // (parameter index, distribution), sorted
};

}  // namespace blocksim
