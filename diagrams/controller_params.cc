#include "diagrams/controller_params.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace blocksim {

ControllerParams ControllerParams::Paper() { return ControllerParams{}; }

ControllerParams ControllerParams::Table2Literal() {
  ControllerParams p;
  p.tau2 = {0.5, 0.05};
  p.tau3 = {0.5, 0.05};
  p.k1 = {0.12, 0.12};
  p.k2 = {0.12, 0.12};
  return p;
}

void ControllerParams::Validate() const {
  auto fail = [](const std::string& field, double value, const char* rule) {
    std::ostringstream msg;
    msg << "ControllerParams: " << field << " = " << value << ", must be " << rule;
    throw std::invalid_argument(msg.str());
  };
  auto positive = [&](const char* field, const Eigen::Vector2d& v) {
    for (int j = 0; j < 2; ++j)
      if (!(v[j] > 0) || !std::isfinite(v[j])) fail(std::string(field) + "[" + std::to_string(j) + "]", v[j], "> 0");
  };
  auto non_negative = [&](const char* field, const Eigen::Vector2d& v) {
    for (int j = 0; j < 2; ++j)
      if (!(v[j] >= 0) || !std::isfinite(v[j])) fail(std::string(field) + "[" + std::to_string(j) + "]", v[j], ">= 0");
  };
  if (!(period_s > 0) || !std::isfinite(period_s)) fail("period_s", period_s, "> 0");
  positive("c1", c1);
  positive("c2", c2);
  non_negative("gamma1", gamma1);
  non_negative("gamma2", gamma2);
  positive("tau2", tau2);
  positive("tau3", tau3);
  positive("k1", k1);
  non_negative("k2", k2);
  positive("kappa2", kappa2);
  non_negative("eta_rho2", eta_rho2);
  non_negative("eta_rho3", eta_rho3);
  non_negative("eta_w2", eta_w2);
  positive("fuzzy_spacing", fuzzy_spacing);
  if (!(rho2_max > 0)) fail("rho2_max", rho2_max, "> 0");
  for (int j = 0; j < 2; ++j) {
    if (!(rho2_initial[j] >= 0 && rho2_initial[j] <= rho2_max)) {
      fail("rho2_initial[" + std::to_string(j) + "]", rho2_initial[j], "within [0, rho2_max]");
    }
  }
  if (!(rho3_bound > 0)) fail("rho3_bound", rho3_bound, "> 0");
  if (!(w2_box > 0)) fail("w2_box", w2_box, "> 0");
  if (!w2_initial.allFinite()) fail("w2_initial", w2_initial[0], "finite");
  for (double eta : {eta_sigma0, eta_sigma1, eta_sigma2, eta_theta, eta_b, eta_m}) {
    if (!(eta >= 0) || !std::isfinite(eta)) fail("an adaptation gain (eta_sigma*, eta_theta, eta_b, eta_m)", eta, ">= 0");
  }
  nominal.Validate();
}

}  // namespace blocksim
