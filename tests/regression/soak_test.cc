// Soak: 600 s of circle_dist with AF_DSMC_DF. Errors stay bounded, every adaptive estimate stays
// inside its projection bounds at every sample, and memory does not grow with simulated time.
#include <gtest/gtest.h>

#include <fstream>

#include "blocks/control/projection_adaptation.h"
#include "diagrams/experiment.h"

namespace blocksim {
namespace {

// Resident memory of this process [bytes], from /proc/self/statm.
long ResidentBytes() {
  long pages_total = 0, pages_resident = 0;
  std::ifstream("/proc/self/statm") >> pages_total >> pages_resident;
  return pages_resident * 4096;
}

void CollectLaws(const Diagram& d, std::vector<const ProjectionAdaptation*>& laws) {
  for (const auto& s : d.subsystems()) {
    if (s->is_diagram()) CollectLaws(static_cast<const Diagram&>(*s), laws);
    if (const auto* law = dynamic_cast<const ProjectionAdaptation*>(s.get())) laws.push_back(law);
  }
}

TEST(Soak, SixHundredSecondsOfDisturbanceRejectionStaySound) {
  Scenario scenario = ScenarioByName("circle_dist");
  ExperimentOptions options;
  options.backend = ArmBackend::kAnalytic;
  options.record_logs = false;  // logs grow with time by design; the soak checks everything else
  ExperimentDiagram e = BuildExperiment(scenario, Variant::kAfDsmcDf, options);
  std::vector<const ProjectionAdaptation*> laws;
  CollectLaws(*e.loop.diagram, laws);
  ASSERT_EQ(laws.size(), 12u);  // W2 ×2, ρ̂2, ρ̂3, σ̂0, σ̂1, σ̂2, θ̂, B̂_r, B̂_l, m̂_r, m̂_l

  auto context = e.loop.diagram->CreateDefaultContext();
  context->set_time(-options.preroll_s);
  const Eigen::Vector2d qd0 = e.loop.reference->Eval(0.0).qd;
  e.loop.plant.SetState(*context, qd0, Eigen::Vector2d::Zero(), e.plant_params.HoldingCurrent(qd0));
  Simulator sim(*e.loop.diagram, std::move(context), options.simulator);
  double worst_error = 0;
  long samples = 0, out_of_bounds = 0;
  Eigen::Vector2d qd, qd_dot;  // filled without allocating: a soak must not churn the heap
  sim.set_monitor([&](const Context& c) {
    ++samples;
    const auto x = c.continuous_state(*e.loop.plant.arm);
    if (c.time() >= 0) {
      e.loop.reference->Eval(c.time(), VectorRef(qd.data(), 2), VectorRef(qd_dot.data(), 2));
      const Eigen::Vector2d error = x.head<2>() - qd;
      worst_error = std::max(worst_error, error.cwiseAbs().maxCoeff());
    }
    for (const ProjectionAdaptation* law : laws) {
      const auto theta = c.discrete_state(*law);
      const auto& p = law->params();
      for (Eigen::Index i = 0; i < theta.size(); ++i) {
        if (!(theta[i] >= p.lower[i] && theta[i] <= p.upper[i])) ++out_of_bounds;
      }
    }
  });
  sim.AdvanceTo(100.0);
  const long resident_at_100 = ResidentBytes();
  sim.AdvanceTo(600.0);
  const long resident_at_600 = ResidentBytes();

  EXPECT_EQ(samples, 602000);  // every 1 ms sample of [−2, 600), plus the pulse edges
  EXPECT_EQ(out_of_bounds, 0);
  EXPECT_LT(worst_error, 2e-3) << "tracking error grew";
  EXPECT_LT(resident_at_600 - resident_at_100, 1 << 20) << "memory grew with simulated time";
}

}  // namespace
}  // namespace blocksim
