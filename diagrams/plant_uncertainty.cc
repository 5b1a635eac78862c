#include "diagrams/plant_uncertainty.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "framework/format.h"
#include "framework/random.h"

namespace blocksim {

namespace {

enum class Sign { kPositive, kNegative, kNonNegative };

// What a parameter perturbs, in either plant: the paper's (an ArmModel) or a robot's (a
// RobotDescription); the actuators are the same structs in both.
struct PlantParts {
  ArmModel* arm = nullptr;
  RobotDescription* robot = nullptr;
  DcMotorParams* motor;
  DeadzoneParams* deadzone;
  FrictionParams* friction;
  int num_joints() const { return arm ? arm->num_joints() : robot->num_joints(); }
};
PlantParts PartsOf(ScorbotParams& p) {
  return {&p.arm, nullptr, &p.motor, &p.deadzone, &p.friction};
}
PlantParts PartsOf(RobotPlantParams& p) {
  return {nullptr, &p.robot, &p.motor, &p.deadzone, &p.friction};
}

// The link moved by movable joint j of a robot.
LinkDescription& MovedLink(RobotDescription& robot, int j) {
  return *robot.FindLink(robot.movable_joints()[j]->child);
}

struct Parameter {
  const char* name;
  bool per_joint;
  bool paper_arm_only;  // the paper's point-mass geometry (lengths, the tip payload)
  Sign sign;
  double& (*at)(PlantParts&, int j);
};

// The catalog: what each name perturbs, and the sign a physical value keeps. A robot's link_mass
// is the mass of the link its joint moves; Sample scales that link's inertia with it (the same
// shape, denser).
const std::vector<Parameter>& Catalog() {
  static const std::vector<Parameter> catalog = {
      {"link_mass", true, false, Sign::kPositive,
       [](PlantParts& p, int j) -> double& {
         return p.arm ? p.arm->links[j].mass_kg : MovedLink(*p.robot, j).mass_kg;
       }},
      {"link_length", true, true, Sign::kPositive,
       [](PlantParts& p, int j) -> double& { return p.arm->links[j].length_m; }},
      {"payload_kg", false, true, Sign::kNonNegative,
       [](PlantParts& p, int) -> double& { return p.arm->payload_kg; }},
      {"motor_resistance", true, false, Sign::kPositive,
       [](PlantParts& p, int j) -> double& { return p.motor->resistance_ohm[j]; }},
      {"motor_inductance", true, false, Sign::kPositive,
       [](PlantParts& p, int j) -> double& { return p.motor->inductance_h[j]; }},
      {"motor_torque_constant", true, false, Sign::kPositive,
       [](PlantParts& p, int j) -> double& { return p.motor->torque_constant[j]; }},
      {"motor_back_emf_constant", true, false, Sign::kPositive,
       [](PlantParts& p, int j) -> double& { return p.motor->back_emf_constant[j]; }},
      {"deadzone_break_right", true, false, Sign::kPositive,
       [](PlantParts& p, int j) -> double& { return p.deadzone->break_right[j]; }},
      {"deadzone_break_left", true, false, Sign::kNegative,
       [](PlantParts& p, int j) -> double& { return p.deadzone->break_left[j]; }},
      {"deadzone_slope_right", true, false, Sign::kPositive,
       [](PlantParts& p, int j) -> double& { return p.deadzone->slope_right[j]; }},
      {"deadzone_slope_left", true, false, Sign::kPositive,
       [](PlantParts& p, int j) -> double& { return p.deadzone->slope_left[j]; }},
      {"friction_sigma0", true, false, Sign::kPositive,
       [](PlantParts& p, int j) -> double& { return p.friction->sigma0[j]; }},
      {"friction_sigma1", true, false, Sign::kNonNegative,
       [](PlantParts& p, int j) -> double& { return p.friction->sigma1[j]; }},
      {"friction_sigma2", true, false, Sign::kNonNegative,
       [](PlantParts& p, int j) -> double& { return p.friction->sigma2[j]; }},
      {"friction_coulomb", true, false, Sign::kPositive,
       [](PlantParts& p, int j) -> double& { return p.friction->coulomb_nm[j]; }},
      {"friction_static", true, false, Sign::kPositive,
       [](PlantParts& p, int j) -> double& { return p.friction->static_nm[j]; }},
      {"friction_stribeck_velocity", true, false, Sign::kPositive,
       [](PlantParts& p, int j) -> double& { return p.friction->stribeck_rad_s[j]; }},
  };
  return catalog;
}

int JointsOf(const Parameter& p, const PlantParts& plant) {
  return p.per_joint ? plant.num_joints() : 1;
}

std::string Column(const Parameter& p, int j) {
  return p.per_joint ? std::string(p.name) + "_" + std::to_string(j + 1) : p.name;
}

}  // namespace

void Distribution::Validate(const std::string& who) const {
  auto fail = [&](const char* field, double v, const char* rule) {
    throw std::invalid_argument(who + ": " + field + " = " + FormatNumber(v) + ", must be " + rule);
  };
  switch (kind) {
    case Kind::kFixed:
      if (!std::isfinite(a)) fail("fixed", a, "finite");
      break;
    case Kind::kUniformPercent:
      if (!(a >= 0) || !std::isfinite(a)) fail("uniform_percent", a, ">= 0 and finite");
      break;
    case Kind::kUniform:
      if (!std::isfinite(a)) fail("uniform low", a, "finite");
      if (!std::isfinite(b)) fail("uniform high", b, "finite");
      if (a > b) fail("uniform low", a, "<= high");
      break;
    case Kind::kNormalPercent:
      if (!(a >= 0) || !std::isfinite(a)) fail("normal_percent", a, ">= 0 and finite");
      if (!(b >= 0) || !std::isfinite(b)) fail("truncate_percent", b, ">= 0 and finite");
      break;
  }
}

std::pair<double, double> Distribution::Range(double nominal) const {
  const double inf = std::numeric_limits<double>::infinity();
  auto around = [&](double percent) {
    const double d = std::abs(nominal) * percent / 100;
    return std::pair{nominal - d, nominal + d};
  };
  switch (kind) {
    case Kind::kFixed: return {a, a};
    case Kind::kUniformPercent: return around(a);
    case Kind::kUniform: return {a, b};
    case Kind::kNormalPercent:
      if (a == 0) return {nominal, nominal};
      return b > 0 ? around(b) : std::pair{-inf, inf};
  }
  return {nominal, nominal};
}

double Distribution::Sample(double nominal, std::uint64_t stream) const {
  switch (kind) {
    case Kind::kFixed: return a;
    case Kind::kUniformPercent: {
      const double u = 2 * UniformAt(stream, 0) - 1;
      return nominal * (1 + u * a / 100);
    }
    case Kind::kUniform: return a + (b - a) * UniformAt(stream, 0);
    case Kind::kNormalPercent: {
      // Truncated by rejection: draw k is the k-th Gaussian of the stream, so it is reproducible.
      for (std::uint64_t k = 0; k < 1000000; ++k) {
        const double g = GaussianAt(stream, k) * a;
        if (b == 0 || std::abs(g) <= b) return nominal * (1 + g / 100);
      }
      throw std::runtime_error("normal_percent " + FormatNumber(a) + " truncate_percent " +
                               FormatNumber(b) + ": no draw inside the truncation in 10^6 tries");
    }
  }
  return nominal;
}

std::string Distribution::Describe() const {
  switch (kind) {
    case Kind::kFixed: return "fixed " + FormatNumber(a);
    case Kind::kUniformPercent: return "uniform_percent " + FormatNumber(a);
    case Kind::kUniform: return "uniform [" + FormatNumber(a) + ", " + FormatNumber(b) + "]";
    case Kind::kNormalPercent:
      return "normal_percent " + FormatNumber(a) +
             (b > 0 ? " truncate_percent " + FormatNumber(b) : std::string());
  }
  return "";
}

const std::vector<std::string>& PlantUncertainty::ParameterNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Parameter& p : Catalog()) n.push_back(p.name);
    return n;
  }();
  return names;
}

void PlantUncertainty::Set(const std::string& parameter, const Distribution& distribution) {
  const auto& names = ParameterNames();
  const auto found = std::find(names.begin(), names.end(), parameter);
  if (found == names.end()) {
    std::string valid;
    for (const auto& n : names) valid += (valid.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown plant parameter '" + parameter + "' (valid: " + valid +
                                ")");
  }
  distribution.Validate(parameter);
  const int index = static_cast<int>(found - names.begin());
  entries_.erase(std::remove_if(entries_.begin(), entries_.end(),
                                [&](const auto& e) { return e.first == index; }),
                 entries_.end());
  entries_.emplace_back(index, distribution);
  std::sort(entries_.begin(), entries_.end(),
            [](const auto& x, const auto& y) { return x.first < y.first; });
}

template <class Plant>
void PlantUncertainty::ValidateAround(Plant nominal) const {
  PlantParts p = PartsOf(nominal);
  for (const auto& [index, d] : entries_) {
    const Parameter& param = Catalog()[index];
    if (param.paper_arm_only && !p.arm) {
      throw std::invalid_argument(
          std::string(param.name) +
          ": only for the paper's arm (a robot's geometry is its URDF file)");
    }
    for (int j = 0; j < JointsOf(param, p); ++j) {
      const double value = param.at(p, j);
      const auto [low, high] = d.Range(value);
      const bool ok = param.sign == Sign::kPositive      ? low > 0
                      : param.sign == Sign::kNegative    ? high < 0
                                                         : low >= 0;
      if (ok) continue;
      const char* rule = param.sign == Sign::kPositive   ? "> 0"
                         : param.sign == Sign::kNegative ? "< 0"
                                                         : ">= 0";
      const double bad = param.sign == Sign::kNegative ? high : low;
      throw std::invalid_argument(
          Column(param, j) + ": " + d.Describe() + " around " + FormatNumber(value) +
          " can reach " + FormatNumber(bad) + ", and the value must stay " + rule +
          (d.kind == Distribution::Kind::kNormalPercent && d.b == 0
               ? " (truncate it: truncate_percent)"
               : " (narrow it)"));
    }
  }
}

void PlantUncertainty::Validate(const ScorbotParams& nominal) const { ValidateAround(nominal); }
void PlantUncertainty::Validate(const RobotPlantParams& nominal) const { ValidateAround(nominal); }

template <class Plant>
std::vector<std::pair<std::string, double>> PlantUncertainty::Perturb(Plant& plant,
                                                                      std::uint64_t seed) const {
  PlantParts p = PartsOf(plant);
  std::vector<std::pair<std::string, double>> values;
  for (const auto& [index, d] : entries_) {
    const Parameter& param = Catalog()[index];
    for (int j = 0; j < JointsOf(param, p); ++j) {
      const std::string column = Column(param, j);
      double& value = param.at(p, j);
      const double nominal = value;
      value = d.Sample(value, Mix64(Mix64(seed) ^ StreamId(column)));
      if (p.robot && std::string_view(param.name) == "link_mass") {  // its inertia too
        for (double& i : MovedLink(*p.robot, j).inertia_kg_m2) i *= value / nominal;
      }
      values.emplace_back(column, value);
    }
  }
  plant.Validate();
  return values;
}

SampledPlant PlantUncertainty::Sample(const ScorbotParams& nominal, std::uint64_t seed) const {
  SampledPlant s{nominal, {}};
  s.values = Perturb(s.plant, seed);
  return s;
}

SampledRobotPlant PlantUncertainty::Sample(const RobotPlantParams& nominal,
                                           std::uint64_t seed) const {
  SampledRobotPlant s{nominal, {}};
  s.values = Perturb(s.plant, seed);
  return s;
}

std::vector<std::string> PlantUncertainty::ColumnNames(int num_joints) const {
  std::vector<std::string> names;
  for (const auto& [index, d] : entries_) {
    const Parameter& param = Catalog()[index];
    for (int j = 0; j < (param.per_joint ? num_joints : 1); ++j) names.push_back(Column(param, j));
  }
  return names;
}

std::string PlantUncertainty::Describe() const {
  std::ostringstream text;
  for (const auto& [index, d] : entries_) text << Catalog()[index].name << ": " << d.Describe() << "\n";
  return text.str();
}

}  // namespace blocksim
