#include "framework/analysis/tune.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "blocks/primitives/adder.h"
#include "blocks/primitives/constant_source.h"
#include "blocks/primitives/gain.h"
#include "blocks/primitives/integrator.h"
#include "blocks/primitives/linear_system.h"
#include "blocks/primitives/multiplexer.h"
#include "blocks/primitives/pid_controller.h"
#include "blocks/primitives/product.h"
#include "framework/diagram_builder.h"
#include "framework/simulator.h"

namespace blocksim {
namespace {

using ::testing::HasSubstr;

std::vector<TuneParameter> Box(int n, double lower, double upper) {
  std::vector<TuneParameter> p;
  for (int i = 0; i < n; ++i) p.push_back({"x" + std::to_string(i), lower, upper});
  return p;
}

TuneObjective Unconstrained(std::function<double(const std::vector<double>&)> f) {
  return [f](int, const std::vector<double>& x) { return TuneEvaluation{f(x), -1, ""}; };
}

TuneOptions Stages(TuneAlgorithm global, int global_evaluations, TuneAlgorithm local,
                   int local_evaluations) {
  TuneOptions o;
  o.global = {global, global_evaluations};
  o.local = {local, local_evaluations};
  o.local_tolerance = 1e-7;
  return o;
}

TEST(Tune, FindsAShiftedQuadraticsMinimum) {
  const std::vector<double> centre = {0.3, -1.2, 2.5};
  const auto f = [&](const std::vector<double>& x) {
    double s = 0;
    for (std::size_t i = 0; i < x.size(); ++i) s += (i + 1.0) * std::pow(x[i] - centre[i], 2);
    return s;
  };
  for (TuneAlgorithm local : {TuneAlgorithm::kCobyla, TuneAlgorithm::kSbplx}) {
    const TuneResult r =
        Tune(Box(3, -3, 3), Unconstrained(f), Stages(TuneAlgorithm::kDirectL, 150, local, 400));
    ASSERT_TRUE(r.Found());
    EXPECT_LE(r.records.size(), 550u);  // within the budgets
    int global = 0;
    for (const TuneRecord& rec : r.records) global += rec.stage == 0;
    EXPECT_EQ(global, 150);  // DIRECT would finish its sweep past NLopt's maxeval
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.Best().values[i], centre[i], 1e-4) << i;
    EXPECT_EQ(r.Best().stage, 1);
  }
}

TEST(Tune, FindsRosenbrocksMinimumIn2To4Dimensions) {
  const auto rosenbrock = [](const std::vector<double>& x) {
    double s = 0;
    for (std::size_t i = 0; i + 1 < x.size(); ++i)
      s += 100 * std::pow(x[i + 1] - x[i] * x[i], 2) + std::pow(1 - x[i], 2);
    return s;
  };
  for (int n = 2; n <= 4; ++n) {
    TuneOptions options = Stages(TuneAlgorithm::kDirectL, 300, TuneAlgorithm::kBobyqa, 3000);
    options.constrained = false;  // BOBYQA alone, not inside an augmented Lagrangian
    const TuneResult r = Tune(Box(n, -2, 2), Unconstrained(rosenbrock), options);
    ASSERT_TRUE(r.Found());
    EXPECT_LT(r.Best().evaluation.objective, 1e-8) << n;
    for (int i = 0; i < n; ++i) EXPECT_NEAR(r.Best().values[i], 1.0, 1e-3) << n << " " << i;
  }
}

// min (x − 2)² + (y − 1)² subject to x + y ≤ 2: the projection of (2, 1) on the line, (1.5, 0.5).
TEST(Tune, FindsAConstrainedOptimumOnItsBoundary) {
  const TuneObjective objective = [](int, const std::vector<double>& v) {
    return TuneEvaluation{std::pow(v[0] - 2, 2) + std::pow(v[1] - 1, 2), v[0] + v[1] - 2, ""};
  };
  struct Case {
    TuneAlgorithm global, local;
    int local_evaluations;
    double tolerance;
  };
  // COBYLA takes the constraint itself; Sbplx and CRS2 through an augmented Lagrangian.
  for (const Case c : {Case{TuneAlgorithm::kDirectL, TuneAlgorithm::kCobyla, 300, 1e-5},
                       Case{TuneAlgorithm::kCrs2, TuneAlgorithm::kSbplx, 3000, 1e-3},
                       Case{TuneAlgorithm::kIsres, TuneAlgorithm::kCobyla, 300, 1e-5}}) {
    const TuneResult r =
        Tune(Box(2, -3, 3), objective, Stages(c.global, 200, c.local, c.local_evaluations));
    const std::string name = NameOf(TuneAlgorithmNames(), c.global);
    ASSERT_TRUE(r.Found()) << name;
    EXPECT_NEAR(r.Best().values[0], 1.5, c.tolerance) << name;
    EXPECT_NEAR(r.Best().values[1], 0.5, c.tolerance) << name;
    EXPECT_LE(r.Best().evaluation.constraint, 0) << name;
  }
}

// f = x over [−1, 1], feasible only for x ≥ 0.25, and no objective at all below 0: the best is
// the boundary, and every candidate with a lower objective is infeasible.
TEST(Tune, AnInfeasibleCandidateIsNeverTheBest) {
  const TuneObjective objective = [](int, const std::vector<double>& v) {
    const double x = v[0];
    return TuneEvaluation{x < 0 ? std::nan("") : x, 0.25 - x, x < 0.25 ? "diverged" : ""};
  };
  for (TuneAlgorithm local : {TuneAlgorithm::kCobyla, TuneAlgorithm::kSbplx}) {
    const TuneResult r =
        Tune({{"x", -1, 1}}, objective, Stages(TuneAlgorithm::kDirectL, 40, local, 200));
    ASSERT_TRUE(r.Found());
    EXPECT_TRUE(r.Best().evaluation.Feasible());
    EXPECT_NEAR(r.Best().values[0], 0.25, 1e-3);
    int lower_and_infeasible = 0;
    for (const TuneRecord& rec : r.records) {
      if (rec.values[0] < r.Best().values[0]) {
        EXPECT_FALSE(rec.evaluation.Feasible()) << rec.index;
        ++lower_and_infeasible;
      }
    }
    EXPECT_GT(lower_and_infeasible, 0);  // the search did try beyond the boundary
  }
}

TEST(Tune, WithNothingFeasibleHasNoBest) {
  const TuneObjective objective = [](int, const std::vector<double>& v) {
    return TuneEvaluation{v[0], 1.0 + v[0] * v[0], "diverged"};
  };
  const TuneResult r = Tune({{"x", -1, 1}}, objective,
                            Stages(TuneAlgorithm::kDirectL, 20, TuneAlgorithm::kCobyla, 20));
  EXPECT_FALSE(r.Found());
  EXPECT_FALSE(r.records.empty());
  try {
    r.Best();
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("no feasible candidate"));
  }
}

// On a log scale the search resolves a minimum three decades below the range's top.
TEST(Tune, SearchesALogScale) {
  const auto f = [](const std::vector<double>& x) { return std::pow(std::log10(x[0]) + 3, 2); };
  const TuneResult r = Tune({{"gain", 1e-6, 1, true}}, Unconstrained(f),
                            Stages(TuneAlgorithm::kDirectL, 30, TuneAlgorithm::kCobyla, 60));
  ASSERT_TRUE(r.Found());
  EXPECT_NEAR(r.Best().values[0], 1e-3, 1e-6);
  for (const TuneRecord& rec : r.records) {
    EXPECT_GE(rec.values[0], 1e-6);
    EXPECT_LE(rec.values[0], 1.0);
  }
}

TEST(Tune, IsRepeatableAndEvaluatesEachCandidateOnce) {
  int calls = 0;
  const TuneObjective objective = [&](int index, const std::vector<double>& v) {
    EXPECT_EQ(index, calls);
    ++calls;
    return TuneEvaluation{std::pow(v[0] - 0.1, 2) + std::pow(v[1] + 0.4, 2), -1, ""};
  };
  const TuneOptions options = Stages(TuneAlgorithm::kCrs2, 80, TuneAlgorithm::kCobyla, 60);
  const TuneResult a = Tune(Box(2, -1, 1), objective, options);
  EXPECT_EQ(calls, static_cast<int>(a.records.size()));
  calls = 0;
  const TuneResult b = Tune(Box(2, -1, 1), objective, options);
  ASSERT_EQ(a.records.size(), b.records.size());
  for (std::size_t k = 0; k < a.records.size(); ++k)
    EXPECT_EQ(a.records[k].values, b.records[k].values);
  calls = 0;
  TuneOptions other = options;
  other.seed = 7;  // CRS2's random population
  const TuneResult c = Tune(Box(2, -1, 1), objective, other);
  EXPECT_NE(a.records[5].values, c.records[5].values);
}

TEST(Tune, AnObjectivesExceptionStopsTheSearchAfterReportingWhatItHad) {
  std::size_t reported = 0;
  const TuneObjective objective = [](int index, const std::vector<double>& v) {
    if (index == 7) throw std::runtime_error("run 7 failed");
    return TuneEvaluation{v[0] * v[0], -1, ""};
  };
  try {
    Tune({{"x", -1, 1}}, objective, {}, [&](const TuneResult& r) { reported = r.records.size(); });
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "run 7 failed");
  }
  EXPECT_EQ(reported, 7u);
  // At the very first candidate too, in either stage.
  for (const TuneOptions& o : {Stages(TuneAlgorithm::kDirectL, 10, TuneAlgorithm::kCobyla, 5),
                               Stages(TuneAlgorithm::kCrs2, 0, TuneAlgorithm::kSbplx, 5)}) {
    const TuneObjective first = [](int, const std::vector<double>&) -> TuneEvaluation {
      throw std::runtime_error("run 0 failed");
    };
    EXPECT_THROW(Tune({{"x", -1, 1}}, first, o), std::runtime_error);
  }
}

TEST(Tune, RefusesBadParametersAndStagesNamingThem) {
  const TuneObjective objective = Unconstrained([](const std::vector<double>& x) { return x[0]; });
  auto message = [&](std::vector<TuneParameter> p, TuneOptions o) {
    try {
      Tune(p, objective, o);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(message({{"k1", 10, 1}}, {}), HasSubstr("'k1': lower 10 must be below upper 1"));
  EXPECT_THAT(message({{"tau2", 0, 1, true}}, {}),
              HasSubstr("'tau2': a log scale needs a positive range"));
  EXPECT_THAT(message({{"x", 0, INFINITY}}, {}), HasSubstr("'x': bounds must be finite"));
  EXPECT_THAT(message({}, {}), HasSubstr("no parameters"));
  EXPECT_THAT(message({{"x", 0, 1}}, Stages(TuneAlgorithm::kCobyla, 5, TuneAlgorithm::kCobyla, 5)),
              HasSubstr("global stage: 'cobyla' is a local algorithm"));
  EXPECT_THAT(message({{"x", 0, 1}}, Stages(TuneAlgorithm::kDirectL, 5, TuneAlgorithm::kCrs2, 5)),
              HasSubstr("local stage: 'crs2' is a global algorithm"));
  EXPECT_THAT(message({{"x", 0, 1}}, Stages(TuneAlgorithm::kDirectL, 0, TuneAlgorithm::kCobyla, 0)),
              HasSubstr("no evaluations"));
}

// ẋ = −a x + b u + d under u = Kp e + Ki ∫e, e = −x, two runs: from x(0) = 1 with d = 0, and from
// rest with a step d. With α = a + b Kp, β = b Ki, the Laplace transforms give
//   run 1: ∫x² = 1/(2α), ∫u² = (Kp² β + Ki²)/(2αβ);   run 2: ∫x² = d²/(2αβ),
// so J = ∫x² + ρ∫u² (run 1) + ∫x² (run 2) = [1 + ρ(Kp² + Ki/b) + d²/(b Ki)]/(2α), whose minimum
// is at Ki* = d/√ρ and ρ b Kp² + 2ρ a Kp − b C = 0, C = 1 + 2 d √ρ / b.
constexpr double kA = 1, kB = 2, kRho = 0.1, kD = 2;

// The cost of one run, integrated by the diagram itself (∫ x² + weight u²).
double RunCost(double kp, double ki, double x0, double disturbance, double weight) {
  DiagramBuilder builder("pi_loop");
  auto& plant = builder.AddSystem<LinearSystem>(
      StateSpace{Matrix::Constant(1, 1, -kA), (Matrix(1, 2) << kB, 1).finished(),
                 Matrix::Identity(1, 1), Matrix::Zero(1, 2)},
      "plant");
  const Vector inf = Vector::Constant(1, INFINITY);
  auto& pi =
      builder.AddSystem<PidController>(PidGains{Vector::Constant(1, kp), Vector::Constant(1, ki),
                                                Vector::Zero(1), Vector::Ones(1), -inf, inf},
                                       "pi");
  auto& error = builder.AddSystem<Gain>(-1, 1, "error");
  auto& dist = builder.AddSystem<ConstantSource>(Vector::Constant(1, disturbance), "d");
  auto& inputs = builder.AddSystem<Multiplexer>(std::vector<int>{1, 1}, "inputs");
  auto& x2 = builder.AddSystem<Product>(1, "x2");
  auto& u2 = builder.AddSystem<Product>(1, "u2");
  auto& weighted = builder.AddSystem<Gain>(weight, 1, "weighted");
  auto& sum = builder.AddSystem<Adder>(std::vector<double>{1, 1}, 1, "sum");
  auto& cost = builder.AddSystem<Integrator>(1, "cost");
  builder.Connect(plant.get_output_port("y"), error.get_input_port("u"));
  builder.Connect(error.get_output_port("y"), pi.get_input_port("e"));
  builder.Connect(pi.get_output_port("u"), inputs.get_input_port(0));
  builder.Connect(dist.get_output_port("y"), inputs.get_input_port(1));
  builder.Connect(inputs.get_output_port("y"), plant.get_input_port("u"));
  builder.Connect(plant.get_output_port("y"), x2.get_input_port("u0"));
  builder.Connect(plant.get_output_port("y"), x2.get_input_port("u1"));
  builder.Connect(pi.get_output_port("u"), u2.get_input_port("u0"));
  builder.Connect(pi.get_output_port("u"), u2.get_input_port("u1"));
  builder.Connect(u2.get_output_port("y"), weighted.get_input_port("u"));
  builder.Connect(x2.get_output_port("y"), sum.get_input_port(0));
  builder.Connect(weighted.get_output_port("y"), sum.get_input_port(1));
  builder.Connect(sum.get_output_port("y"), cost.get_input_port("u"));
  builder.ExportOutput(cost.get_output_port("y"), "cost");
  auto diagram = builder.Build();
  SimulatorConfig config;
  config.scheme = IntegrationScheme::kRk45;
  config.rk45.rtol = 1e-10;
  config.rk45.atol = 1e-12;
  Simulator sim(*diagram, config);
  sim.get_mutable_context().SetContinuousState(plant, Vector::Constant(1, x0));
  sim.AdvanceTo(30);  // the slowest pole of the optimum decays as e^{−2t}
  return diagram->EvalOutput(sim.get_mutable_context(), "cost")[0];
}

TEST(Tune, APiLoopsGainsLandOnTheClosedFormOptimum) {
  const double ki_opt = kD / std::sqrt(kRho);
  const double c = 1 + 2 * kD * std::sqrt(kRho) / kB;
  const double kp_opt =
      (-kRho * kA + std::sqrt(kRho * kRho * kA * kA + kRho * kB * kB * c)) / (kRho * kB);
  // The diagram's cost is the closed form's (so the test's premise holds).
  const auto closed_form = [&](double kp, double ki) {
    return (1 + kRho * (kp * kp + ki / kB) + kD * kD / (kB * ki)) / (2 * (kA + kB * kp));
  };
  const double j = RunCost(1.3, 2.1, 1, 0, kRho) + RunCost(1.3, 2.1, 0, kD, 0);
  ASSERT_NEAR(j, closed_form(1.3, 2.1), 1e-8);

  const TuneObjective objective = [](int, const std::vector<double>& g) {
    return TuneEvaluation{RunCost(g[0], g[1], 1, 0, kRho) + RunCost(g[0], g[1], 0, kD, 0), -1, ""};
  };
  TuneOptions options = Stages(TuneAlgorithm::kDirectL, 40, TuneAlgorithm::kCobyla, 80);
  options.local_tolerance = 1e-6;
  const TuneResult r = Tune({{"kp", 0.1, 20, true}, {"ki", 0.1, 50, true}}, objective, options);
  ASSERT_TRUE(r.Found());
  EXPECT_NEAR(r.Best().values[0], kp_opt, 2e-3 * kp_opt);
  EXPECT_NEAR(r.Best().values[1], ki_opt, 2e-3 * ki_opt);
  EXPECT_NEAR(r.Best().evaluation.objective, closed_form(kp_opt, ki_opt), 1e-7);
}

}  // namespace
}  // namespace blocksim
