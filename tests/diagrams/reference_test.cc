// A user-supplied reference trajectory (CSV) in place of the built-in ones.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "blocks/trajectories/csv_joint_trajectory.h"
#include "diagrams/experiment.h"

namespace blocksim {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

std::string WriteSineCsv(const std::string& name, bool with_velocity, double step_s) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream out(path);
  out.precision(17);
  out << "t,q1,q2" << (with_velocity ? ",dq1,dq2" : "") << "\n";
  for (int k = 0; k * step_s <= 20.0 + 1e-12; ++k) {
    const double t = k * step_s, q = 0.005 * std::sin(1.2566 * t), dq = 0.005 * 1.2566 * std::cos(1.2566 * t);
    out << t << ',' << q << ',' << q;
    if (with_velocity) out << ',' << dq << ',' << dq;
    out << "\n";
  }
  return path;
}

TEST(CsvJointTrajectory, FiniteDifferencesApproximateTheVelocity) {
  const CsvJointTrajectory csv(WriteSineCsv("blocksim_ref_fd.csv", false, 1e-2));
  EXPECT_FALSE(csv.has_velocity_columns());
  for (double t : {0.505, 3.0, 12.345}) {
    const JointReference r = csv.Eval(t);
    EXPECT_NEAR(r.qd[0], 0.005 * std::sin(1.2566 * t), 1e-7);  // h²/8·max|q̈d| = 9.9e-8
    EXPECT_NEAR(r.qd_dot[1], 0.005 * 1.2566 * std::cos(1.2566 * t), 1e-6);
  }
  EXPECT_EQ(csv.Eval(-1.0).qd_dot, Eigen::Vector2d::Zero());  // pre-roll hold
  EXPECT_EQ(csv.Eval(25.0).qd, csv.Eval(20.0).qd);
}

TEST(ReferenceCsv, TracksLikeTheBuiltInSine) {
  ExperimentOptions options;
  options.backend = ArmBackend::kAnalytic;
  options.w2_log_period_s = 0;
  const RunResult builtin = RunExperiment(ScenarioByName("sine"), Variant::kAfDsmcD, options);
  for (bool with_velocity : {true, false}) {
    options.reference_csv = WriteSineCsv("blocksim_ref_run.csv", with_velocity, 1e-3);
    const RunResult r = RunExperiment(ScenarioByName("sine"), Variant::kAfDsmcD, options);
    ASSERT_FALSE(r.diverged) << r.stop_reason;
    for (int j = 0; j < 2; ++j) {
      EXPECT_NEAR(r.rms_rad[j] / builtin.rms_rad[j], 1.0, 0.02) << "velocity columns " << with_velocity;
    }
  }
}

TEST(ReferenceCsv, BadFilesAreNamedWithLineAndColumn) {
  const auto dir = std::filesystem::temp_directory_path();
  auto write = [&](const std::string& name, const std::string& text) {
    const std::string path = (dir / name).string();
    std::ofstream(path) << text;
    return path;
  };
  ExperimentOptions options;
  options.backend = ArmBackend::kAnalytic;
  auto error = [&](const std::string& path) {
    options.reference_csv = path;
    try {
      RunExperiment(ScenarioByName("sine"), Variant::kAfDsc, options);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(no exception)");
  };
  EXPECT_THAT(error(write("ref_time.csv", "t,q1,q2\n0,0,0\n1,0,0\n0.5,0,0\n")),
              AllOf(HasSubstr("ref_time.csv' line 4, column 1 ('t')"), HasSubstr("does not increase")));
  EXPECT_THAT(error(write("ref_dq.csv", "t,q1,q2,dq1\n0,0,0,0\n1,0,0,0\n")),
              AllOf(HasSubstr("ref_dq.csv"), HasSubstr("no column 'dq2'")));
  EXPECT_THAT(error(write("ref_past.csv", "t,q1,q2\n-2,0,0\n-1,0,0\n")),
              AllOf(HasSubstr("ref_past.csv"), HasSubstr("must extend past t = 0")));
  EXPECT_THAT(error(write("ref_one.csv", "t,q1,q2\n0,0,0\n")), HasSubstr("at least 2 rows"));
  EXPECT_THAT(error((dir / "no_such_reference.csv").string()), HasSubstr("no_such_reference.csv"));
}

}  // namespace
}  // namespace blocksim
