// Parameter structs that list their fields once (framework/fields.h): validation messages, YAML
// round trips of every struct, errors that name the file, line and key, and a params file that
// repeats the defaults giving the same run bit for bit.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "diagrams/experiment.h"
#include "diagrams/params_files.h"
#include "diagrams/robot_experiment.h"
#include "framework/yaml_fields.h"
#include "tests/vectors.h"

namespace blocksim {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Every number of a struct in declaration order (enums as their index, bools as 0/1, texts by
// length): what two structs must share to be the same parameters.
struct Flatten {
  std::vector<double> values;
  std::vector<std::string> texts;
  template <class T>
  void Visit(const char*, T& value, const char* = "", Limits = {}) {
    if constexpr (std::is_arithmetic_v<T>) {
      values.push_back(static_cast<double>(value));
    } else if constexpr (std::is_same_v<T, Vector>) {
      for (double v : value) values.push_back(v);
    } else if constexpr (std::is_same_v<T, std::string>) {
      texts.push_back(value);
    } else if constexpr (requires { value[0].Serialize(this); }) {
      for (auto& item : value) item.Serialize(this);
    } else {
      value.Serialize(this);
    }
  }
  template <class E>
  void Visit(const char*, E& value, const NameTable<E>&) {
    values.push_back(static_cast<double>(value));
  }
};

// Changes every field to another value within its limits, each by a different amount, so that a
// field the file drops or swaps with another shows.
struct Perturb {
  double k = 1.0;
  double Next(double v, const Limits& limits) {
    k += 0.0137;
    const double moved = v * (1 + k / 10) + k / 7;
    return limits.Admits(moved) ? moved : v * 0.5 + limits.high * 0.5;
  }
  template <class T>
  void Visit(const char*, T& value, const char* = "", Limits limits = {}) {
    if constexpr (std::is_same_v<T, double>) {
      value = Next(value, limits);
    } else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, std::uint64_t>) {
      value = limits.Admits(static_cast<double>(value) - 1) ? value - 1 : value + 1;
    } else if constexpr (std::is_same_v<T, bool>) {
      value = !value;
    } else if constexpr (std::is_same_v<T, std::string>) {
      value += "_changed.csv";
    } else if constexpr (std::is_same_v<T, Vector>) {
      for (double& v : value) v = Next(v, limits);
    } else if constexpr (requires { value[0].Serialize(this); }) {
      for (auto& item : value) item.Serialize(this);
    } else {
      value.Serialize(this);
    }
  }
  template <class E>
  void Visit(const char*, E& value, const NameTable<E>& table) {
    value = table.back().first == value ? table.front().first : table.back().first;
  }
};

template <class P>
Flatten FlattenOf(const P& p) {
  Flatten f;
  const_cast<P&>(p).Serialize(&f);
  return f;
}

// Write → read into the defaults → the same numbers, every one changed from the defaults.
template <class P>
void ExpectRoundTrip(const P& defaults, int joints) {
  P changed = defaults;
  Perturb perturb;
  changed.Serialize(&perturb);
  const Flatten before = FlattenOf(defaults), after = FlattenOf(changed);
  ASSERT_EQ(before.values.size(), after.values.size());
  ASSERT_FALSE(after.values.empty());
  for (std::size_t i = 0; i < before.values.size(); ++i)
    ASSERT_NE(before.values[i], after.values[i]) << "value " << i << " was not perturbed";

  const std::string text = FieldsToYaml(changed);
  P read = defaults;
  const YamlFile file = YamlFile::FromText(text, "round_trip.yaml");
  file.Read(file.root(), "", &read, joints);
  const Flatten reread = FlattenOf(read);
  ASSERT_EQ(reread.values.size(), after.values.size());
  for (std::size_t i = 0; i < after.values.size(); ++i)
    EXPECT_EQ(reread.values[i], after.values[i]) << "value " << i << " in\n"
                                                 << text;  // bit for bit
  EXPECT_EQ(reread.texts, after.texts);
}

TEST(ParamsFile, EveryStructRoundTripsBitForBit) {
  ExpectRoundTrip(DcMotorParams::Paper(), 2);
  ExpectRoundTrip(DeadzoneParams::Paper(), 2);
  ExpectRoundTrip(FrictionParams::Paper(), 2);
  ExpectRoundTrip(ArmModel::ScorbotPaper(), -1);
  ExpectRoundTrip(ScorbotParams::Paper(), 2);
  ExpectRoundTrip(ControllerParams::Paper(), 2);
  ExpectRoundTrip(EstimateLaws::Paper(FrictionParams::Paper(), DeadzoneParams::Paper()), 2);
  ExpectRoundTrip(SensorOptions::Ideal(3), 3);
  ExpectRoundTrip(SimulatorConfig{}, -1);
  ExpectRoundTrip(RobotRunOptions{}, -1);
  ExpectRoundTrip(ExperimentOptions{}, 2);
  ExpectRoundTrip(ScenarioByName("circle_dist"), -1);
  RobotParams robot;  // RobotPlantParams, ControllerParams and RobotRunOptions together
  robot.setup.plant.motor = DcMotorParams::Paper();
  robot.setup.plant.deadzone = DeadzoneParams::Paper();
  robot.setup.plant.friction = FrictionParams::Paper();
  robot.setup.controller = ControllerParams::Paper();
  ExpectRoundTrip(robot, 2);
}

TEST(ParamsFile, AFileGivesOnlyWhatItChanges) {
  ControllerParams c = ControllerParams::Paper();
  const YamlFile file =
      YamlFile::FromText("k1: [10, 20]\nlaws:\n  rho3:\n    gain: [0, 0]\n", "f.yaml");
  file.Read(file.root(), "", &c, 2);
  EXPECT_EQ(c.k1, V2(10, 20));
  EXPECT_EQ(c.laws.rho3.gain, V2(0, 0));
  EXPECT_EQ(c.c1, ControllerParams::Paper().c1);
  EXPECT_EQ(c.laws.rho3.upper, ControllerParams::Paper().laws.rho3.upper);
}

void ExpectReadError(const std::string& text, const std::string& message) {
  ExperimentOptions options;
  const YamlFile file = YamlFile::FromText(text, "bad.yaml");
  EXPECT_THAT([&] { file.Read(file.root(), "", &options, 2); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(message)))
      << text;
}

TEST(ParamsFile, BadFilesNameTheFileLineAndKey) {
  ExpectReadError("preroll_s: 1\ncontroller:\n  c3: [1, 2]\n",
                  "bad.yaml:3: key 'controller.c3': unknown key (valid: period_s, c1, c2,");
  ExpectReadError("controller:\n  c1: [1, fast]\n",
                  "bad.yaml:2: key 'controller.c1[1]': 'fast' is not a number");
  ExpectReadError("controller:\n  c1: [1, -5]\n",
                  "bad.yaml:2: key 'controller.c1[1]': -5, must be > 0");
  ExpectReadError("controller:\n  c1: [1, 2, 3]\n",
                  "bad.yaml:2: key 'controller.c1': has 3 entries, expected one per joint (2)");
  ExpectReadError("controller:\n  c1: 3\n",
                  "bad.yaml:2: key 'controller.c1': must be a list, one number per joint");
  ExpectReadError("plant:\n  motor: 3\n", "bad.yaml:2: key 'plant.motor': must be a map");
  ExpectReadError("sensors:\n  adc_bits: 40\n",
                  "bad.yaml:2: key 'sensors.adc_bits': 40, must be in [1, 32]");
  ExpectReadError("sensors:\n  adc_bits: 4.5\n", "key 'sensors.adc_bits': '4.5' is not an integer");
  ExpectReadError("sensors:\n  encoders: maybe\n",
                  "key 'sensors.encoders': 'maybe' is not true or false");
  ExpectReadError("backend: fast\n",
                  "bad.yaml:1: key 'backend': unknown name 'fast' (valid: simbody, analytic)");
  ExpectReadError("random_seed: -1\n", "key 'random_seed': '-1' is not an integer >= 0");
  ExpectReadError("preroll_s: 1\npreroll_s: 2\n",
                  "bad.yaml:2: key 'preroll_s': written twice (first on line 1)");
  ExpectReadError("plant:\n  arm:\n    links:\n      - {length_m: 0.3, mass_kg: 0}\n",
                  "bad.yaml:4: key 'plant.arm.links[0].mass_kg': 0, must be > 0");
  // Integers are decimal (yaml-cpp alone reads 012 as octal 10), a leading + allowed.
  ExperimentOptions options;
  YamlFile decimal = YamlFile::FromText("random_seed: 010\nsensors: {adc_bits: +012}\n", "d.yaml");
  decimal.Read(decimal.root(), "", &options, 2);
  EXPECT_EQ(options.random_seed, 10u);
  EXPECT_EQ(options.sensors.adc_bits, 12);
  ExpectReadError("sensors:\n  adc_bits: 0x12\n",
                  "bad.yaml:2: key 'sensors.adc_bits': '0x12' is not an integer");
  ExpectReadError(
      "random_seed: 18446744073709551616\n",
      "key 'random_seed': '18446744073709551616' is out of the range of an integer >= 0");
  // A file is one UTF-8 document, and an empty one says so.
  for (const auto& [text, message] :
       {std::pair<std::string, std::string>{"preroll_s: 1\n---\npreroll_s: 2\n",
                                            "t.yaml:2: the YAML document ends here"},
        // yaml-cpp 0.7's LoadAll loops for ever on this (found by the study fuzzer).
        {"# a comment\n, stray\n", "t.yaml:2: the YAML document ends here"},
        {"", "t.yaml: the file is empty"},
        {"# nothing\n", "t.yaml: the file is empty"},
        {std::string("preroll_s: 1\0\n", 14), "t.yaml: not a text file (not UTF-8 at byte 12)"},
        {"\xff\xfep\0r\0", "t.yaml: not a text file (not UTF-8 at byte 0)"}}) {
    EXPECT_THAT([&] { YamlFile::FromText(text, "t.yaml"); },
                ThrowsMessage<std::invalid_argument>(HasSubstr(message)))
        << text;
  }
  EXPECT_THAT([] { YamlFile("/tmp"); }, ThrowsMessage<std::invalid_argument>(
                                            HasSubstr("cannot open '/tmp': it is a folder")));
  EXPECT_THAT([] { YamlFile::FromText("a: [1, 2\n", "syntax.yaml"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("syntax.yaml:2: YAML syntax")));
  EXPECT_THAT([] { YamlFile("/nonexistent/p.yaml"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("cannot open '/nonexistent/p.yaml'")));
}

TEST(ParamsFile, ValidationMessagesComeFromTheFieldList) {
  DcMotorParams m = DcMotorParams::Paper();
  m.inductance_h[1] = -1;
  EXPECT_THAT(
      [&] { m.Validate("motor"); },
      ThrowsMessage<std::invalid_argument>(HasSubstr("motor: inductance_h[1] = -1, must be > 0")));
  ControllerParams c = ControllerParams::Paper();
  c.friction.sigma1 = V2(1, -2);
  EXPECT_THAT([&] { c.Validate(); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("ControllerParams: friction.sigma1[1] = -2, must be >= 0")));
  SensorOptions s = SensorOptions::Realistic(2);
  s.dac_bits = 0;
  EXPECT_THAT([&] { s.Validate(2); }, ThrowsMessage<std::invalid_argument>(HasSubstr(
                                          "SensorOptions: dac_bits = 0, must be in [1, 32]")));
  EXPECT_EQ(Limits::Finite().Describe(), "finite");
  EXPECT_EQ(Limits::Positive().Describe(), "> 0");
  EXPECT_EQ(Limits::NonNegative().Describe(), ">= 0");
  EXPECT_EQ(Limits::Between(1, 32).Describe(), "in [1, 32]");
  EXPECT_FALSE(Limits::Positive().Admits(0));
  EXPECT_TRUE(Limits::NonNegative().Admits(0));
  EXPECT_FALSE(Limits::Finite().Admits(std::numeric_limits<double>::infinity()));
}

TEST(ParamsFile, AFileThatRepeatsTheDefaultsGivesTheSameRunBitForBit) {
  ExperimentOptions defaults;
  defaults.backend = ArmBackend::kAnalytic;
  defaults.sensors = SensorOptions::Realistic(2);  // the chain's noise too
  ExperimentOptions read;
  const YamlFile file = YamlFile::FromText(FieldsToYaml(defaults), "defaults.yaml");
  file.Read(file.root(), "", &read, 2);
  Scenario scenario = ScenarioByName("sine");
  scenario.duration_s = 0.5;
  defaults.preroll_s = read.preroll_s = 0.2;
  const RunResult a = RunExperiment(scenario, Variant::kAfDsmcDf, defaults);
  const RunResult b = RunExperiment(scenario, Variant::kAfDsmcDf, read);
  ASSERT_GT(a.rms_samples, 0);
  EXPECT_EQ(a.rms_rad, b.rms_rad);
  EXPECT_EQ(a.integrator.derivative_evaluations, b.integrator.derivative_evaluations);
}

}  // namespace
}  // namespace blocksim
