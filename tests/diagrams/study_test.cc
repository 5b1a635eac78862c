// Robustness studies: the distributions against their bounds and moments, the plant uncertainty
// (only what is uncertain moves, non-physical ranges are refused), the study file's errors with
// their line and key, a study sample against the plain experiment, and the SQLite store (exact
// round trip, resume, another study's database refused).
#include "diagrams/study.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "blocks/trajectories/sine_trajectory.h"
#include "diagrams/plant_uncertainty.h"
#include "diagrams/study_database.h"
#include "framework/random.h"

namespace blocksim {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(Distribution, UniformPercentStaysInItsBandWithTheRightMoments) {
  const Distribution d = Distribution::UniformPercent(20);
  double sum = 0, sum2 = 0;
  const int n = 100000;
  for (int k = 0; k < n; ++k) {
    const double v = d.Sample(5.0, Mix64(k));
    ASSERT_GE(v, 4.0);
    ASSERT_LE(v, 6.0);
    sum += v;
    sum2 += v * v;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 5.0, 0.01);             // σ of the mean: 0.577 / √n ≈ 0.002
  EXPECT_NEAR(var, 1.0 / 3.0, 0.01);        // (2 · 1)² / 12
  EXPECT_EQ(d.Range(5.0), std::make_pair(4.0, 6.0));
}

TEST(Distribution, TruncatedNormalStaysInsideTheTruncation) {
  const Distribution d = Distribution::NormalPercent(10, 15);
  double sum = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double v = d.Sample(2.0, Mix64(k + 7));
    ASSERT_GE(v, 2.0 * 0.85);
    ASSERT_LE(v, 2.0 * 1.15);
    sum += v;
  }
  EXPECT_NEAR(sum / n, 2.0, 0.005);
  EXPECT_TRUE(std::isinf(Distribution::NormalPercent(10).Range(2.0).second));
  EXPECT_EQ(Distribution::Fixed(3.5).Sample(1.0, 99), 3.5);
  const double u = Distribution::Uniform(1, 2).Sample(0, 5);
  EXPECT_TRUE(u >= 1 && u <= 2);
}

TEST(PlantUncertainty, OnlyTheUncertainParametersMoveEachJointOnItsOwn) {
  PlantUncertainty u;
  u.Set("friction_sigma0", Distribution::UniformPercent(20));
  u.Set("link_mass", Distribution::UniformPercent(10));
  const ScorbotParams nominal = ScorbotParams::Paper();
  const SampledPlant s = u.Sample(nominal, 12345);
  EXPECT_THAT(u.ColumnNames(2), ::testing::ElementsAre("link_mass_1", "link_mass_2",
                                                       "friction_sigma0_1", "friction_sigma0_2"));
  ASSERT_EQ(s.values.size(), 4u);
  EXPECT_EQ(s.values[0].second, s.plant.arm.links[0].mass_kg);
  EXPECT_EQ(s.values[3].second, s.plant.friction.sigma0[1]);
  for (int j = 0; j < 2; ++j) {
    EXPECT_NE(s.plant.friction.sigma0[j], nominal.friction.sigma0[j]);
    EXPECT_LE(std::abs(s.plant.friction.sigma0[j] / nominal.friction.sigma0[j] - 1), 0.2);
    EXPECT_LE(std::abs(s.plant.arm.links[j].mass_kg / nominal.arm.links[j].mass_kg - 1), 0.1);
    EXPECT_EQ(s.plant.friction.sigma1[j], nominal.friction.sigma1[j]);  // not uncertain
    EXPECT_EQ(s.plant.motor.resistance_ohm[j], nominal.motor.resistance_ohm[j]);
  }
  // Joints are drawn on their own; the same seed gives the same plant.
  EXPECT_NE(s.plant.friction.sigma0[0] / nominal.friction.sigma0[0],
            s.plant.friction.sigma0[1] / nominal.friction.sigma0[1]);
  EXPECT_EQ(u.Sample(nominal, 12345).values, s.values);
  EXPECT_NE(u.Sample(nominal, 12346).values, s.values);
}

TEST(PlantUncertainty, NonPhysicalRangesAreRefusedNamingTheParameter) {
  PlantUncertainty u;
  u.Set("link_mass", Distribution::UniformPercent(150));
  EXPECT_THAT([&] { u.Validate(ScorbotParams::Paper()); },
              ThrowsMessage<std::invalid_argument>(
                  AllOf(HasSubstr("link_mass_1: uniform_percent 150 around 12.1 can reach -6.0"),
                        HasSubstr("must stay > 0"))));
  PlantUncertainty normal;
  normal.Set("friction_coulomb", Distribution::NormalPercent(5));
  EXPECT_THAT([&] { normal.Validate(ScorbotParams::Paper()); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("truncate it: truncate_percent")));
  normal.Set("friction_coulomb", Distribution::NormalPercent(5, 50));
  EXPECT_NO_THROW(normal.Validate(ScorbotParams::Paper()));
  PlantUncertainty left;
  left.Set("deadzone_break_left", Distribution::Uniform(-0.1, 0.1));
  EXPECT_THAT([&] { left.Validate(ScorbotParams::Paper()); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("must stay < 0")));
  EXPECT_THAT([&] { left.Set("mass", Distribution::Fixed(1)); },
              ThrowsMessage<std::invalid_argument>(
                  AllOf(HasSubstr("unknown plant parameter 'mass'"), HasSubstr("link_mass"))));
  EXPECT_THAT([&] { left.Set("link_mass", Distribution::UniformPercent(-5)); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("uniform_percent = -5")));
}

const char* kStudy = R"(scenarios: [circle]
variants: [AF_DSMC, AF_DSMC_DF]
samples_per_cell: 3
seed: 9
plant: analytic
integrator: {scheme: rk45, rtol: 1.0e-6, atol: 1.0e-12}
database: unused.sqlite
uncertainty:
  friction_sigma0: {uniform_percent: 20}
  payload_kg: {uniform: [0, 0.5]}
)";

TEST(Study, ReadsItsSettings) {
  const Study s = ParseStudy(kStudy, "test.yaml");
  EXPECT_EQ(s.scenarios, std::vector<std::string>{"circle"});
  EXPECT_EQ(s.variants, (std::vector<Variant>{Variant::kAfDsmc, Variant::kAfDsmcDf}));
  EXPECT_EQ(s.samples_per_cell, 3);
  EXPECT_EQ(s.seed, 9u);
  EXPECT_EQ(s.simulator.scheme, IntegrationScheme::kRk45);
  EXPECT_EQ(s.simulator.rk45.atol, 1e-12);
  ASSERT_EQ(s.Cells().size(), 2u);
  EXPECT_EQ(s.Cells()[1].Name(), "circle/AF_DSMC_DF");
  EXPECT_THAT(s.uncertainty.Describe(), HasSubstr("friction_sigma0: uniform_percent 20"));
}

// controller: and a plant: map overlay CONTROL.md's and Table 1's values; a study that gives
// them is another study (its identity says so), one without them keeps the paper's identity.
TEST(Study, ControllerAndPlantSectionsOverlayThePaper) {
  std::string text = kStudy;
  text.replace(
      text.find("plant: analytic"), 15,
      "plant: {backend: simbody, friction: {sigma0: [5000, 8000]}}\ncontroller: {k1: [100, 200]}");
  const Study s = ParseStudy(text, "sections.yaml");
  EXPECT_EQ(s.backend, ArmBackend::kSimbody);
  EXPECT_EQ(s.plant.friction.sigma0[0], 5000);
  EXPECT_EQ(s.plant.friction.sigma0[1], 8000);
  EXPECT_EQ(s.plant.friction.sigma1, FrictionParams::Paper().sigma1);
  EXPECT_EQ(s.controller.k1[1], 200);
  EXPECT_EQ(s.controller.c1, ControllerParams::Paper().c1);
  const auto identity = s.Identity();
  auto has = [&](const char* key) {
    return std::any_of(identity.begin(), identity.end(),
                       [&](const auto& kv) { return kv.first == key; });
  };
  EXPECT_TRUE(has("plant_params") && has("controller_params"));
  const auto paper = ParseStudy(kStudy, "paper.yaml").Identity();
  EXPECT_TRUE(std::none_of(paper.begin(), paper.end(),
                           [](const auto& kv) { return kv.first == "controller_params"; }));

  std::string bad = kStudy;
  bad.replace(bad.find("plant: analytic"), 15, "plant: analytic\ncontroller:\n  k9: [1, 1]");
  EXPECT_THAT([&] { ParseStudy(bad, "bad.yaml"); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("bad.yaml:7: key 'controller.k9': unknown key")));
  bad = kStudy;
  bad.replace(bad.find("plant: analytic"), 15, "plant: {backend: fast}");
  EXPECT_THAT([&] { ParseStudy(bad, "bad.yaml"); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("bad.yaml:5: key 'plant.backend': unknown name 'fast'")));
  bad = kStudy;
  bad.replace(bad.find("plant: analytic"), 15, "plant: {deadzone: {break_left: [1, 1]}}");
  EXPECT_THAT(
      [&] { ParseStudy(bad, "bad.yaml"); },
      ThrowsMessage<std::invalid_argument>(HasSubstr(
          "bad.yaml:5: key 'plant': ScorbotParams.deadzone: break_left[0] = 1 > break_right[0]")));
}

void ExpectStudyError(const std::string& text, const std::string& message) {
  EXPECT_THAT([&] { ParseStudy(text, "bad.yaml"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(message)))
      << text;
}

TEST(Study, ErrorsNameTheFileTheLineAndTheKey) {
  std::string text = kStudy;
  ExpectStudyError(text + "sampels: 4\n", "bad.yaml:11: key 'sampels': unknown key (valid: ");
  // A key written twice is an error, not "the last one wins".
  ExpectStudyError(text + "seed: 10\n", "bad.yaml:11: key 'seed': written twice (first on line 4)");
  ExpectStudyError(std::string(kStudy).replace(text.find("samples_per_cell: 3"), 19,
                                               "samples_per_cell: three"),
                   "bad.yaml:3: key 'samples_per_cell': 'three' is not an integer");
  ExpectStudyError(std::string(kStudy).replace(text.find("samples_per_cell: 3"), 19,
                                               "samples_per_cell: 0"),
                   "bad.yaml:3: key 'samples_per_cell': must be >= 1");
  ExpectStudyError(std::string(kStudy).replace(text.find("rtol: 1.0e-6"), 12, "rtol: -1"),
                   "bad.yaml:6: key 'integrator.rtol': must be > 0");
  ExpectStudyError(std::string(kStudy).replace(text.find("atol: 1.0e-12"), 13, "atol: 1e309"),
                   "key 'integrator.atol': '1e309' is not a number");
  ExpectStudyError(std::string(kStudy).replace(text.find("[circle]"), 8, "[square]"),
                   "bad.yaml:1: key 'scenarios': unknown scenario 'square'");
  ExpectStudyError(text + "  friction_sigma9: {uniform_percent: 1}\n",
                   "bad.yaml:11: key 'uncertainty.friction_sigma9': unknown key");
  ExpectStudyError(text + "  link_mass: {uniform_percent: 200}\n",
                   "key 'uncertainty': link_mass_1: uniform_percent 200");
  ExpectStudyError(text + "  link_length: {uniform_percent: 5, normal_percent: 2}\n",
                   "bad.yaml:11: key 'uncertainty.link_length': needs exactly one of");
  ExpectStudyError("scenarios: [circle\n", "bad.yaml:2: YAML syntax");
  ExpectStudyError("seed: 1\n", "key 'scenarios': missing");
  ExpectStudyError("- 1\n- 2\n", "a study is a YAML map");
  EXPECT_THAT([] { LoadStudy("/nonexistent/study.yaml"); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("cannot open study file '/nonexistent/study.yaml'")));
}

// A sample whose distributions are all fixed at Table 1's values is the plain experiment: the
// study adds nothing but the perturbation.
TEST(Study, ASampleOnTheNominalPlantIsThePlainExperiment) {
  Study s = ParseStudy(kStudy, "test.yaml");
  s.uncertainty = PlantUncertainty();
  s.uncertainty.Set("link_mass", Distribution::UniformPercent(0));  // uncertain by 0 %
  Scenario short_circle = ScenarioByName("circle");
  short_circle.duration_s = 1.0;
  const StudyCell cell{&short_circle, Variant::kAfDsmcDf};
  const SampleOutput nominal = RunStudySample(s, cell, 77);
  ExperimentOptions options;
  options.backend = ArmBackend::kAnalytic;
  options.simulator = s.simulator;
  options.estimates_log_period_s = options.w2_log_period_s = 0;
  const RunResult plain = RunExperiment(short_circle, Variant::kAfDsmcDf, options);
  ASSERT_EQ(nominal.values.size(), 2u + s.OutcomeNames().size());  // m1, m2, outcome
  EXPECT_EQ(nominal.values[0], ScorbotParams::Paper().arm.links[0].mass_kg);
  EXPECT_EQ(nominal.values[2], plain.rms_rad[0]);
  EXPECT_EQ(nominal.values[3], plain.rms_rad[1]);
  EXPECT_EQ(nominal.values[4], plain.max_abs_error_rad.maxCoeff());
  EXPECT_EQ(nominal.values[5], 0);  // did not diverge
  EXPECT_GT(plain.rms_rad[0], 0);
}

// A robot's study: robot: names a URDF file, whose parameter file beside it is read; plant: is an
// engine or RobotPlantParams' fields; the paper's geometry parameters and scenarios are refused.
const std::string kModelsDir = BLOCKSIM_MODELS_DIR;
std::string RobotStudy(const std::string& more = "") {
  return "robot: " + kModelsDir +
         "/three_link_arm.urdf\nscenarios: [sine]\nvariants: [AF_DSC]\n"
         "samples_per_cell: 2\nplant: simbody\ndatabase: unused.sqlite\n" +
         more;
}

TEST(Study, ARobotsStudyReadsItsRobotItsParameterFileAndItsEngine) {
  const Study s =
      ParseStudy(RobotStudy("uncertainty:\n  link_mass: {uniform_percent: 10}\n"), "robot.yaml");
  ASSERT_TRUE(s.on_robot());
  EXPECT_EQ(s.num_joints(), 3);
  EXPECT_EQ(s.robot_params.setup.plant.engine, Engine::kSimbody);
  // The wrist's drive from models/three_link_arm.yaml, not the paper's elbow.
  EXPECT_GT(s.robot_params.setup.plant.motor.resistance_ohm[2], 100);
  EXPECT_THAT(s.OutcomeNames(), ::testing::ElementsAre("rms_q1_rad", "rms_q2_rad", "rms_q3_rad",
                                                       "max_abs_error_rad", "diverged"));
  EXPECT_THAT(s.uncertainty.ColumnNames(3),
              ::testing::ElementsAre("link_mass_1", "link_mass_2", "link_mass_3"));
  const auto identity = s.Identity();
  EXPECT_TRUE(std::any_of(identity.begin(), identity.end(), [](const auto& kv) {
    return kv.first == "plant" && kv.second == "simbody";
  }));
}

TEST(Study, ARobotsLinkMassScalesTheLinksInertiaWithIt) {
  const Study s =
      ParseStudy(RobotStudy("uncertainty:\n  link_mass: {uniform_percent: 10}\n"), "robot.yaml");
  const RobotPlantParams& nominal = s.robot_params.setup.plant;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const SampledRobotPlant sampled = s.uncertainty.Sample(nominal, seed);
    ASSERT_EQ(sampled.values.size(), 3u);
    for (int j = 0; j < 3; ++j) {
      const std::string& link = nominal.robot.movable_joints()[j]->child;
      const LinkDescription& before = *nominal.robot.FindLink(link);
      const LinkDescription& after = *sampled.plant.robot.FindLink(link);
      const double factor = after.mass_kg / before.mass_kg;
      EXPECT_EQ(sampled.values[j].second, after.mass_kg);
      EXPECT_GE(factor, 0.9);
      EXPECT_LE(factor, 1.1);
      for (int k = 0; k < 9; ++k)
        EXPECT_NEAR(after.inertia_kg_m2[k], factor * before.inertia_kg_m2[k], 1e-15) << link << k;
    }
  }
}

TEST(Study, ARobotsStudyRefusesWhatIsOnlyThePapers) {
  ExpectStudyError(RobotStudy("uncertainty:\n  link_length: {uniform_percent: 5}\n"),
                   "key 'uncertainty': link_length: only for the paper's arm");
  ExpectStudyError(std::string(RobotStudy()).replace(RobotStudy().find("[sine]"), 6, "[circle]"),
                   "bad.yaml:2: key 'scenarios': a robot's study runs the sine on every joint; "
                   "'circle' is for the paper's arm");
  ExpectStudyError(std::string(RobotStudy()).replace(RobotStudy().find("simbody"), 7, "mujoco"),
                   "bad.yaml:5: key 'plant': unknown engine 'mujoco'");
  ExpectStudyError(
      std::string(RobotStudy()).replace(RobotStudy().find("three_link_arm.urdf"), 19, "none.urdf"),
      "bad.yaml:1: key 'robot': ");
}

// A robot's sample with nothing uncertain is the plain run of RunRobotTracking.
TEST(Study, ARobotsSampleOnTheNominalPlantIsThePlainRun) {
  std::string text = RobotStudy("uncertainty:\n  link_mass: {uniform_percent: 0}\n");
  Study s = ParseStudy(text.replace(text.find("simbody"), 7, "featherstone"), "r.yaml");
  Scenario short_sine = ScenarioByName("sine");
  short_sine.duration_s = 0.5;
  const SampleOutput sample = RunStudySample(s, {&short_sine, Variant::kAfDsc}, 5);
  RobotRunOptions options = s.robot_params.run;
  options.simulator = s.simulator;
  options.logging.estimates_period_s = options.logging.w2_period_s = 0;
  const ClosedLoopRun plain = RunRobotTracking(
      s.robot_params.setup, Variant::kAfDsc,
      std::make_unique<SineTrajectory>(Vector::Constant(3, 0.005), 1.2566), 0.5, options);
  ASSERT_EQ(sample.values.size(), 3u + s.OutcomeNames().size());
  for (int j = 0; j < 3; ++j) EXPECT_EQ(sample.values[3 + j], plain.rms_rad[j]) << j;
  EXPECT_EQ(sample.values[6], plain.max_abs_error_rad.maxCoeff());
  EXPECT_EQ(sample.values[7], 0);
}

class StudyDatabaseTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = (std::filesystem::temp_directory_path() /
             ("study_test_" + std::to_string(::getpid()) + ".sqlite"))
                .string();
    Remove();
  }
  void TearDown() override { Remove(); }
  void Remove() {
    for (const char* suffix : {"", "-wal", "-shm"}) std::remove((path_ + suffix).c_str());
  }
  std::string path_;
};

TEST_F(StudyDatabaseTest, StoresExactlyAndResumes) {
  const Study s = ParseStudy(kStudy, "test.yaml");
  MonteCarloResult r;
  r.index = 2;
  r.seed = 0xFEDCBA9876543210ull;  // above INT64_MAX: stored as its bits
  r.output.values = {1.0 / 3, 2.5e-300, 0.1, 0.2, 0.3, 0.4, 7e-5, 8e-5, 9e-5, 1};
  r.output.values.resize(s.uncertainty.ColumnNames(2).size() + s.OutcomeNames().size(), 0.5);
  r.output.note = "diverged at t = 3 s";
  r.wall_s = 0.25;
  {
    StudyDatabase db(path_, s);
    EXPECT_TRUE(db.Finished().empty());
    db.Insert("circle/AF_DSMC", r);
    MonteCarloResult failed = r;
    failed.index = 0;
    failed.error = "boom";
    db.Insert("circle/AF_DSMC", failed);
  }
  StudyDatabase again(path_, s);  // the same study: resumes
  EXPECT_EQ(again.Finished(), (std::set<std::pair<std::string, std::int64_t>>{
                                  {"circle/AF_DSMC", 0}, {"circle/AF_DSMC", 2}}));
  const auto rows = again.Rows();
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].reason, "error: boom");
  EXPECT_TRUE(std::isnan(rows[0].values[0]));
  EXPECT_EQ(rows[0].values.back(), 1);  // a failed sample counts as diverged
  EXPECT_EQ(rows[1].seed, r.seed);
  for (std::size_t k = 0; k + 1 < rows[1].values.size(); ++k) EXPECT_EQ(rows[1].values[k], r.output.values[k]);
  EXPECT_EQ(rows[1].reason, "diverged at t = 3 s");
  EXPECT_EQ(rows[1].wall_s, 0.25);
  EXPECT_THROW(again.Insert("circle/AF_DSMC", r), std::runtime_error);  // stored once
}

TEST_F(StudyDatabaseTest, AnotherStudysDatabaseIsRefusedNamingTheDifferences) {
  { StudyDatabase db(path_, ParseStudy(kStudy, "test.yaml")); }
  std::string other = kStudy;
  other.replace(other.find("seed: 9"), 7, "seed: 10");
  other.replace(other.find("uniform_percent: 20"), 19, "uniform_percent: 25");
  EXPECT_THAT([&] { StudyDatabase db(path_, ParseStudy(other, "other.yaml")); },
              ThrowsMessage<std::runtime_error>(
                  AllOf(HasSubstr("holds another study's samples"),
                        HasSubstr("seed: database '9', study '10'"),
                        HasSubstr("uniform_percent 25"))));
  // More samples per cell, or another path, are the same study.
  std::string more = kStudy;
  more.replace(more.find("samples_per_cell: 3"), 19, "samples_per_cell: 30");
  EXPECT_NO_THROW(StudyDatabase(path_, ParseStudy(more, "more.yaml")));
  EXPECT_THAT([] { StudyDatabase db("/nonexistent/dir/x.sqlite", ParseStudy(kStudy, "t.yaml")); },
              ThrowsMessage<std::runtime_error>(HasSubstr("cannot open database '/nonexistent/dir/x.sqlite'")));
}

TEST_F(StudyDatabaseTest, OneHolderAtATimeNamingTheProcessThatHoldsIt) {
  const Study s = ParseStudy(kStudy, "test.yaml");
  {
    StudyDatabase first(path_, s);
    EXPECT_THAT([&] { StudyDatabase second(path_, s); },
                ThrowsMessage<std::runtime_error>(
                    AllOf(HasSubstr("database '" + path_ + "' is in use by process " +
                                    std::to_string(::getpid())),
                          HasSubstr("another --db"))));
  }
  EXPECT_NO_THROW(StudyDatabase(path_, s));  // released when the holder closed
}

// Another program's SQLite file, or a file that is not SQLite at all, is refused before anything
// is written to it: it keeps every byte.
TEST_F(StudyDatabaseTest, AFileThatIsNotOursIsRefusedAndLeftAsItIs) {
  auto bytes = [&] {
    std::ifstream in(path_, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path_.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, "CREATE TABLE samples (x INTEGER); INSERT INTO samples VALUES (42);",
                           nullptr, nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(db);
  }
  const std::string before = bytes();
  EXPECT_THAT([&] { StudyDatabase db(path_, ParseStudy(kStudy, "t.yaml")); },
              ThrowsMessage<std::runtime_error>(
                  AllOf(HasSubstr("'" + path_ + "' is not a blocksim study database"),
                        HasSubstr("its tables: samples"))));
  EXPECT_EQ(bytes(), before);
  for (const char* suffix : {"-wal", "-shm"}) EXPECT_FALSE(std::filesystem::exists(path_ + suffix));

  Remove();
  std::ofstream(path_) << "time,value\n0,1\n";
  EXPECT_THAT(
      [&] { StudyDatabase db(path_, ParseStudy(kStudy, "t.yaml")); },
      ThrowsMessage<std::runtime_error>(AllOf(HasSubstr(path_), HasSubstr("not a database"))));
  EXPECT_EQ(bytes(), "time,value\n0,1\n");
}

}  // namespace
}  // namespace blocksim
