// Where a periodic map starts: a context before the loop's first sample, or in the middle of
// one, is taken to the next sample, so the map is the loop's and not a transient's.
#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <unsupported/Eigen/MatrixFunctions>

#include "blocks/primitives/adder.h"
#include "blocks/primitives/constant_source.h"
#include "blocks/primitives/linear_system.h"
#include "blocks/primitives/pid_controller.h"
#include "framework/analysis/linearize.h"
#include "framework/context.h"
#include "framework/diagram_builder.h"

namespace blocksim {
namespace {

// ẋ = −a x + b u under a sampled PID with a filtered derivative, e = r − x.
constexpr double kPlantA = 2, kPlantB = 3, kSample = 1e-3, kSetPoint = 0.5;
constexpr double kP = 4, kI = 20, kD = 0.05, kTauD = 5e-3;

std::unique_ptr<Diagram> SampledPidLoop() {
  DiagramBuilder b("pid_loop");
  auto& plant = b.AddSystem<LinearSystem>(
      StateSpace{Matrix::Constant(1, 1, -kPlantA), Matrix::Constant(1, 1, kPlantB),
                 Matrix::Identity(1, 1), Matrix::Zero(1, 1)},
      "plant");
  auto& r = b.AddSystem<ConstantSource>(Vector::Constant(1, kSetPoint), "r");
  auto& error = b.AddSystem<Adder>(std::vector<double>{1, -1}, 1, "error");
  const double inf = std::numeric_limits<double>::infinity();
  PidGains gains{Vector::Constant(1, kP),    Vector::Constant(1, kI),   Vector::Constant(1, kD),
                 Vector::Constant(1, kTauD), Vector::Constant(1, -inf), Vector::Constant(1, inf)};
  auto& pid = b.AddSystem<DiscretePidController>(gains, kSample, "pid");
  b.Connect(r.get_output_port("y"), error.get_input_port("u0"));
  b.Connect(plant.get_output_port("y"), error.get_input_port("u1"));
  b.Connect(error.get_output_port("y"), pid.get_input_port("e"));
  b.Connect(pid.get_output_port("u"), plant.get_input_port("u"));
  return b.Build();
}

// The loop over one sample in s_k = [x_k, I_k, D_k−1, e_k−1] (before sample k), by hand from
// the PID's difference equations and the plant's exact discretisation φ, γ.
Eigen::VectorXcd PidLoopMultipliers() {
  const double phi = std::exp(-kPlantA * kSample);
  const double gamma = kPlantB * (1 - phi) / kPlantA;
  const double c = 1 / (kTauD + kSample);
  Eigen::RowVector4d e, d, u;
  e << -1, 0, 0, 0;                     // e_k = r − x_k, r dropped
  d << -kD * c, 0, kTauD * c, -kD * c;  // D_k = (τ D_k−1 + kd (e_k − e_k−1)) / (τ + T)
  u = kP * e + Eigen::RowVector4d(0, 1, 0, 0) + d;  // u_k = kp e_k + I_k + D_k
  Eigen::Matrix4d M;
  M.row(0) = phi * Eigen::RowVector4d(1, 0, 0, 0) + gamma * u;
  M.row(1) = Eigen::RowVector4d(0, 1, 0, 0) + kI * kSample * e;
  M.row(2) = d;
  M.row(3) = e;
  return M.eigenvalues();
}

// The largest distance from a multiplier expected to the nearest one got, or from a multiplier
// got to 0 when it is not the nearest to any expected (the realisation's extra states).
double Miss(const Eigen::VectorXcd& got, const Eigen::VectorXcd& expected) {
  std::vector<bool> matched(got.size(), false);
  double miss = 0;
  for (const auto& want : expected) {
    Eigen::Index nearest = 0;
    (got.array() - want).abs().minCoeff(&nearest);
    matched[nearest] = true;
    miss = std::max(miss, std::abs(got[nearest] - want));
  }
  for (Eigen::Index k = 0; k < got.size(); ++k)
    if (!matched[k]) miss = std::max(miss, std::abs(got[k]));
  return miss;
}

// From 0.3 ms, before the first sample: the derivative's "first sample" branch used to be in
// the map, which then read unstable; from 3.0005 s, the middle of a sample.
TEST(PeriodicStart, BeforeTheFirstSampleOrBetweenTwoTheMapStartsAtTheNextSample) {
  const Eigen::VectorXcd expected = PidLoopMultipliers();
  for (double t : {0.0, 0.3e-3, 3.0005}) {
    auto d = SampledPidLoop();
    auto context = d->CreateDefaultContext();
    context->set_time(t);
    const LinearModel m = LinearizePeriodicMap(*d, *context, kSample);
    EXPECT_NEAR(m.time_s, std::ceil(t / kSample - 1e-9) * kSample, 1e-12) << t;
    EXPECT_LT(Miss(m.A.eigenvalues(), expected), 1e-6) << "from t = " << t;
    EXPECT_TRUE(m.trusted) << m.worst_entry;
  }
}

}  // namespace
}  // namespace blocksim
