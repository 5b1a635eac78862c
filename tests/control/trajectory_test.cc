// Joint-space trajectories for any number of joints: the sine per joint, the quintic waypoints
// and the CSV reference, against their closed forms and finite differences.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "blocks/trajectories/csv_joint_trajectory.h"
#include "blocks/trajectories/sine_trajectory.h"
#include "blocks/trajectories/waypoint_trajectory.h"
#include "framework/context.h"

namespace blocksim {
namespace {

using ::testing::HasSubstr;

Vector V3(double a, double b, double c) { return (Vector(3) << a, b, c).finished(); }

// q̇d against central differences of qd, over [t0, t1).
void ExpectVelocityIsTheDerivative(const JointTrajectory& r, double t0, double t1, double tol) {
  const double h = 1e-6;
  for (double t = t0; t < t1; t += 0.0371) {
    const Vector fd = (r.Eval(t + h).qd - r.Eval(t - h).qd) / (2 * h);
    EXPECT_LT((fd - r.Eval(t).qd_dot).cwiseAbs().maxCoeff(), tol) << "t = " << t;
  }
}

TEST(SineTrajectory, EachJointHasItsAmplitudeFrequencyPhaseAndOffset) {
  const SineTrajectory sine(V3(0.1, 0.2, 0.05), V3(1.0, 2.0, 3.0), V3(0.0, 0.5, -1.0),
                            V3(0.3, -0.2, 1.0), 0.0);
  ASSERT_EQ(sine.num_joints(), 3);
  ASSERT_EQ(sine.get_output_port("qd").size(), 3);
  const double t = 1.7;
  const JointReference r = sine.Eval(t);
  EXPECT_NEAR(r.qd[1], -0.2 + 0.2 * std::sin(2.0 * t + 0.5), 1e-15);
  EXPECT_NEAR(r.qd_dot[2], 0.05 * 3.0 * std::cos(3.0 * t - 1.0), 1e-15);
  // Before the start: held at qd(t0) = o + A sin φ, at rest.
  const JointReference before = sine.Eval(-1.0);
  EXPECT_NEAR(before.qd[2], 1.0 + 0.05 * std::sin(-1.0), 1e-15);
  EXPECT_EQ(before.qd_dot, Vector::Zero(3));
  ExpectVelocityIsTheDerivative(sine, 0.01, 5, 1e-8);
}

TEST(SineTrajectory, OutputsThroughTheContextEqualEval) {
  const SineTrajectory sine(V3(0.1, 0.2, 0.05), 1.3);
  auto ctx = sine.CreateDefaultContext();
  ctx->set_time(0.9);
  EXPECT_EQ(Vector(sine.EvalOutput(*ctx, "qd")), sine.Eval(0.9).qd);
  EXPECT_EQ(Vector(sine.EvalOutput(*ctx, "qd_dot")), sine.Eval(0.9).qd_dot);
}

TEST(SineTrajectory, BadParametersAreNamed) {
  EXPECT_THAT([] { SineTrajectory s(V3(0.1, 0.1, 0.1), V3(1, 0, 1), V3(0, 0, 0), V3(0, 0, 0)); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("frequency_rad_s[1] = 0, must be > 0")));
  EXPECT_THAT(
      [] { SineTrajectory s(V3(0.1, 0.1, 0.1), V3(1, 1, 1), Vector::Zero(2), V3(0, 0, 0)); },
      ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("phase_rad has 2 entries")));
}

// One quintic segment: qd = a + (b − a)(10 s³ − 15 s⁴ + 6 s⁵), s = (t − t0)/T.
TEST(WaypointTrajectory, QuinticSegmentsRestAtEveryWaypoint) {
  const WaypointTrajectory way({0.0, 2.0, 3.0},
                               {V3(0, 0, 0), V3(0.4, -0.2, 1.0), V3(0.1, 0.1, 0.1)});
  ASSERT_EQ(way.num_joints(), 3);
  for (double t : {0.0, 2.0, 3.0}) EXPECT_LT(way.Eval(t).qd_dot.norm(), 1e-15) << t;
  EXPECT_EQ(way.Eval(2.0).qd, V3(0.4, -0.2, 1.0));
  EXPECT_EQ(way.Eval(-1.0).qd, V3(0, 0, 0));  // pre-roll
  EXPECT_EQ(way.Eval(9.0).qd, V3(0.1, 0.1, 0.1));
  const double s = 0.3, shape = 10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5);
  EXPECT_NEAR(way.Eval(0.6).qd[2], 1.0 * shape, 1e-15);
  // The midpoint of a segment is halfway, at the peak speed 15/8 Δq / T.
  EXPECT_NEAR(way.Eval(1.0).qd[0], 0.2, 1e-15);
  EXPECT_NEAR(way.Eval(1.0).qd_dot[1], 15.0 / 8.0 * -0.2 / 2.0, 1e-14);
  ExpectVelocityIsTheDerivative(way, 0.01, 3, 1e-8);
}

TEST(WaypointTrajectory, BadWaypointsAreNamed) {
  EXPECT_THAT([] { WaypointTrajectory w({0.0}, {V3(0, 0, 0)}); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("at least 2 waypoints")));
  EXPECT_THAT(
      [] {
        WaypointTrajectory w({0.0, 1.0, 1.0}, {V3(0, 0, 0), V3(1, 1, 1), V3(2, 2, 2)});
      },
      ::testing::ThrowsMessage<std::invalid_argument>(
          HasSubstr("waypoint 2: time 1 s must be after 1 s")));
  EXPECT_THAT(
      [] {
        WaypointTrajectory w({0.0, 1.0}, {V3(0, 0, 0), Vector::Zero(2)});
      },
      ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("waypoint 1 has 2 joints")));
}

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(CsvJointTrajectory, ThreeJointsInterpolatedAndDifferenced) {
  const CsvJointTrajectory csv(
      WriteFile("blocksim_three.csv", "t,q1,q2,q3\n0,0,1,2\n1,0.5,1,1\n2,1,1,0\n"));
  ASSERT_EQ(csv.num_joints(), 3);
  const JointReference r = csv.Eval(0.5);
  EXPECT_NEAR(r.qd[0], 0.25, 1e-15);
  EXPECT_NEAR(r.qd[2], 1.5, 1e-15);
  EXPECT_NEAR(r.qd_dot[0], 0.5, 1e-15);  // one-sided, then central differences
  EXPECT_NEAR(r.qd_dot[2], -1.0, 1e-15);
  EXPECT_EQ(csv.Eval(-1).qd_dot, Vector::Zero(3));
}

TEST(CsvJointTrajectory, VelocityColumnsMustCoverEveryJoint) {
  const std::string path =
      WriteFile("blocksim_partial_dq.csv", "t,q1,q2,q3,dq1,dq3\n0,0,0,0,0,0\n1,1,1,1,1,1\n");
  EXPECT_THAT([&] { CsvJointTrajectory csv(path); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("dq2")));
}

}  // namespace
}  // namespace blocksim
