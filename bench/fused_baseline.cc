#include "bench/fused_baseline.h"

#include <algorithm>
#include <cmath>

namespace blocksim::fused {

namespace {

using V2 = Eigen::Vector2d;
using M2 = Eigen::Matrix2d;

// Point-mass 2-link arm of eq. 67.
struct Arm {
  double m1, m2, l1, l2, g;
  M2 Mass(const V2& q) const {
    const double c2 = std::cos(q[1]);
    M2 m;
    m << (m1 + m2) * l1 * l1 + m2 * l2 * l2 + 2 * m2 * l1 * l2 * c2, m2 * l2 * l2 + m2 * l1 * l2 * c2,
        m2 * l2 * l2 + m2 * l1 * l2 * c2, m2 * l2 * l2;
    return m;
  }
  // q̈ = M⁻¹ (τ − C q̇ − G) written out as the closed-form plant block computes it: two sin/cos
  // pairs, cos(q1+q2) by the angle sum, det M = m2 L1² L2² (m1 + m2 sin² q2), one division.
  V2 Acceleration(const V2& q, const V2& qd, const V2& tau) const {
    const double s1 = std::sin(q[0]), c1 = std::cos(q[0]);
    const double s2 = std::sin(q[1]), c2 = std::cos(q[1]);
    const double c12 = c1 * c2 - s1 * s2;
    const double a = m2 * l1 * l2, m22 = m2 * l2 * l2;
    const double m12 = m22 + a * c2, m11 = (m1 + m2) * l1 * l1 + m22 + 2 * a * c2;
    const double g2 = m2 * g * l2 * c12, g1 = (m1 + m2) * g * l1 * c1 + g2;
    const double r1 = tau[0] + a * s2 * (qd[1] * qd[1] + 2 * qd[0] * qd[1]) - g1;
    const double r2 = tau[1] - a * s2 * qd[0] * qd[0] - g2;
    const double inverse_det = 1.0 / (m1 * m2 * l1 * l1 * l2 * l2 + a * a * s2 * s2);
    return {(m22 * r1 - m12 * r2) * inverse_det, (m11 * r2 - m12 * r1) * inverse_det};
  }
  V2 Bias(const V2& q, const V2& qd) const {  // C q̇ + G
    const double h = m2 * l1 * l2 * std::sin(q[1]);
    const double c12 = std::cos(q[0] + q[1]);
    return {-h * (qd[1] * qd[1] + 2 * qd[0] * qd[1]) + (m1 + m2) * g * l1 * std::cos(q[0]) + m2 * g * l2 * c12,
            h * qd[0] * qd[0] + m2 * g * l2 * c12};
  }
};

double Stribeck(double v, double fc, double fs, double vs) {
  return fc + (fs - fc) * std::exp(-(v / vs) * (v / vs));
}

// 7 sets per input: right shoulder, 5 Gaussians, left shoulder (CONTROL.md 4.3).
void Memberships(double x, double d, double mu[7]) {
  mu[0] = 1 / (1 + std::exp(-(x - 3 * d) / (0.5 * d)));
  for (int l = 1; l < 6; ++l) mu[l] = std::exp(-std::pow((x - d * (3 - l)) / d, 2));
  mu[6] = 1 / (1 + std::exp((x + 3 * d) / (0.5 * d)));
}

}  // namespace

FusedResult RunSine(FusedVariant variant, const ScorbotParams& p, const ControllerParams& c) {
  const bool df = variant == FusedVariant::kAfDsmcDf;
  const Arm arm{p.arm.links[0].mass_kg, p.arm.links[1].mass_kg + p.arm.payload_kg, p.arm.links[0].length_m,
                p.arm.links[1].length_m, p.arm.gravity_m_s2};
  // The controller's nominal arm is Table 1's (ControllerParams::Paper's TwoLinkModel).
  const ArmModel nom = ArmModel::ScorbotPaper();
  const Arm nominal{nom.links[0].mass_kg, nom.links[1].mass_kg, nom.links[0].length_m,
                    nom.links[1].length_m, nom.gravity_m_s2};
  const V2 n = p.motor.gear_ratio, kt = p.motor.torque_constant, kb = p.motor.back_emf_constant;
  const V2 lm = p.motor.inductance_h, rm = p.motor.resistance_ohm;
  const V2 nkt = n.cwiseProduct(kt);
  const auto& fr = p.friction;
  const auto& dz = p.deadzone;
  const V2 gamma1 = df ? V2(c.gamma1) : V2::Zero(), gamma2 = df ? V2(c.gamma2) : V2::Zero();
  const V2 k2 = df ? V2(c.k2) : V2::Zero();
  const double ts = c.period_s, amplitude = 0.005, omega = 1.2566;
  const EstimateLaws& L = c.laws;  // CONTROL.md 4.9's table

  // Plant state x = [q, q̇, i, z] and its right-hand side under a held voltage.
  using X = Eigen::Matrix<double, 8, 1>;
  FusedResult result;
  V2 volts = V2::Zero();
  auto rhs = [&](const X& x, X& dx) {
    const V2 q = x.segment<2>(0), qd = x.segment<2>(2), i = x.segment<2>(4), z = x.segment<2>(6);
    V2 tau, tf, zdot;
    for (int j = 0; j < 2; ++j) {
      const double u = nkt[j] * i[j];
      tau[j] = u >= dz.break_right[j] ? dz.slope_right[j] * (u - dz.break_right[j])
               : u <= dz.break_left[j] ? dz.slope_left[j] * (u - dz.break_left[j]) : 0.0;
      const double h = std::abs(qd[j]) / Stribeck(qd[j], fr.coulomb_nm[j], fr.static_nm[j], fr.stribeck_rad_s[j]);
      zdot[j] = qd[j] - fr.theta[j] * fr.sigma0[j] * h * z[j];
      tf[j] = fr.sigma0[j] * z[j] + fr.sigma1[j] * zdot[j] + fr.sigma2[j] * qd[j];
    }
    dx.segment<2>(0) = qd;
    dx.segment<2>(2) = arm.Acceleration(q, qd, tau - tf);
    dx.segment<2>(4) = (volts - rm.cwiseProduct(i) - kb.cwiseProduct(n).cwiseProduct(qd)).cwiseQuotient(lm);
    dx.segment<2>(6) = zdot;
    ++result.derivative_evaluations;
  };

  // Initial state (CONTROL.md 6): at rest at qd(0) = 0, holding current, W2 warm start.
  X x = X::Zero();
  {
    const V2 g = arm.Bias(V2::Zero(), V2::Zero());
    for (int j = 0; j < 2; ++j) {
      const double u = g[j] >= 0 ? g[j] / dz.slope_right[j] + dz.break_right[j]
                                 : g[j] / dz.slope_left[j] + dz.break_left[j];
      x[4 + j] = u / nkt[j];
    }
  }
  const V2 w0 = -(nominal.Mass(V2::Zero()).inverse() * nominal.Bias(V2::Zero(), V2::Zero()));
  Eigen::Matrix<double, 49, 2> w2;
  for (int j = 0; j < 2; ++j) w2.col(j).setConstant(w0[j]);
  V2 xi2 = V2::Zero(), xi3 = V2::Zero(), rho2 = c.laws.rho2.initial, rho3 = V2::Zero(),
     zhat = V2::Zero();
  V2 s0 = fr.sigma0, s1 = fr.sigma1, s2 = fr.sigma2, th = fr.theta;
  V2 br = dz.slope_right.cwiseProduct(dz.break_right), bl = dz.slope_left.cwiseProduct(dz.break_left);
  V2 mr = dz.slope_right, ml = dz.slope_left;
  bool started = false;

  const std::int64_t k0 = -2000, k_end = 20000;  // samples t_k = k Ts, k ∈ [−2000, 20000)
  V2 sum = V2::Zero();
  std::int64_t counted = 0;
  X k1, k2s, k3, k4;
  for (std::int64_t k = k0; k < k_end; ++k) {
    const double t = static_cast<double>(k) * ts;
    const V2 q = x.segment<2>(0), qdot = x.segment<2>(2), i = x.segment<2>(4);
    const V2 qd = t < 0 ? V2::Zero() : V2::Constant(amplitude * std::sin(omega * t));
    const V2 qd_dot = t < 0 ? V2::Zero() : V2::Constant(amplitude * omega * std::cos(omega * t));
    result.times.push_back(t);
    result.q1.push_back(q[0]);
    result.q2.push_back(q[1]);
    if (t >= 0) {
      sum += (q - qd).cwiseAbs2();
      ++counted;
    }
    // --- controller at t_k (CONTROL.md 4.1–4.8), everything from sample-k values ---
    const M2 mn = nominal.Mass(q), gn = mn.inverse();
    const V2 e1 = q - qd, e1_dot = qdot - qd_dot;
    const V2 alpha1 = -c.c1.cwiseProduct(e1) + qd_dot;
    if (!started) xi2 = alpha1;
    const V2 xi2_dot = (alpha1 - xi2).cwiseQuotient(c.tau2);
    Eigen::Matrix<double, 49, 2> basis;
    V2 f2;
    for (int j = 0; j < 2; ++j) {
      double ma[7], mb[7], total = 0;
      Memberships(e1[j], c.fuzzy_spacing[j], ma);
      Memberships(e1_dot[j], c.fuzzy_spacing[j], mb);
      for (int a = 0; a < 7; ++a)
        for (int b = 0; b < 7; ++b) total += (basis(a * 7 + b, j) = ma[a] * mb[b]);
      basis.col(j) /= total;
      f2[j] = w2.col(j).dot(basis.col(j));
    }
    const V2 e2 = qdot - xi2;
    V2 rob2;
    for (int j = 0; j < 2; ++j) rob2[j] = rho2[j] * std::tanh(e2[j] * rho2[j] / c.kappa2[j]);
    V2 tf_hat = V2::Zero(), zhat_dot = V2::Zero(), a_obs = V2::Zero();
    if (df) {
      for (int j = 0; j < 2; ++j) {
        a_obs[j] = th[j] * s0[j] * std::abs(qdot[j]) /
                   Stribeck(qdot[j], fr.coulomb_nm[j], fr.static_nm[j], fr.stribeck_rad_s[j]);
        zhat_dot[j] = qdot[j] - a_obs[j] * zhat[j];
        tf_hat[j] = s0[j] * zhat[j] + s1[j] * zhat_dot[j] + s2[j] * qdot[j];
      }
    }
    const V2 alpha2 = -c.c2.cwiseProduct(e2) - e1 - f2 + xi2_dot + gn * tf_hat - rob2;
    V2 alpha2c = alpha2, uc = V2::Zero(), delta = V2::Zero();
    if (df) {
      const V2 tau_d = mn * alpha2;
      for (int j = 0; j < 2; ++j) {
        delta[j] = tau_d[j] >= 0 ? 1.0 : 0.0;
        uc[j] = delta[j] == 1.0 ? (tau_d[j] + br[j]) / mr[j] : (tau_d[j] + bl[j]) / ml[j];
      }
      alpha2c = gn * uc;
    }
    if (!started) xi3 = alpha2c;
    const V2 xi3_dot = (alpha2c - xi3).cwiseQuotient(c.tau3);
    const V2 e3 = gn * nkt.cwiseProduct(i) - xi3;
    const V2 chi = gamma1.cwiseProduct(e1) + gamma2.cwiseProduct(e2) + e3;
    const V2 s = e2 + gamma2.cwiseProduct(chi);
    const V2 phi = gn.transpose() * s;
    const V2 s2n_dot = e3 + (xi3 - alpha2c) - c.c2.cwiseProduct(e2) - e1 - rob2;
    const V2 f3n = -gn * nkt.cwiseQuotient(lm).cwiseProduct(rm.cwiseProduct(i) + kb.cwiseProduct(n).cwiseProduct(qdot));
    V2 sgn;
    for (int j = 0; j < 2; ++j) sgn[j] = (chi[j] > 0) - (chi[j] < 0);
    const V2 v3 = -f3n - e2 - gamma1.cwiseProduct(e1_dot) - gamma2.cwiseProduct(s2n_dot) - rho3 + xi3_dot -
                  c.k1.cwiseProduct(chi) - k2.cwiseProduct(sgn);
    volts = lm.cwiseQuotient(nkt).cwiseProduct(mn * v3);  // held by the ZOH over [t_k, t_k+1)

    // --- updates, from the values above (CONTROL.md 4.9) ---
    for (int j = 0; j < 2; ++j) {
      xi2[j] = alpha1[j] + (xi2[j] - alpha1[j]) * std::exp(-ts / c.tau2[j]);
      xi3[j] = alpha2c[j] + (xi3[j] - alpha2c[j]) * std::exp(-ts / c.tau3[j]);
      for (int r = 0; r < 49; ++r) {
        w2(r, j) = std::clamp(w2(r, j) + ts * c.eta_w2[j] * s[j] * basis(r, j), w0[j] - c.w2_box, w0[j] + c.w2_box);
      }
      rho2[j] = std::clamp(rho2[j] + ts * L.rho2.gain[j] * std::abs(e2[j]), L.rho2.lower[j],
                           L.rho2.upper[j]);
      rho3[j] =
          std::clamp(rho3[j] + ts * L.rho3.gain[j] * chi[j], L.rho3.lower[j], L.rho3.upper[j]);
      if (df) {
        const double h = std::abs(qdot[j]) / Stribeck(qdot[j], fr.coulomb_nm[j], fr.static_nm[j], fr.stribeck_rad_s[j]);
        const double theta_reg = s1[j] * s0[j] * h * zhat[j];
        const double s0_new = std::clamp(s0[j] + ts * L.sigma0.gain[j] * phi[j] * zhat[j],
                                         L.sigma0.lower[j], L.sigma0.upper[j]);
        const double s1_new = std::clamp(s1[j] + ts * L.sigma1.gain[j] * phi[j] * zhat_dot[j],
                                         L.sigma1.lower[j], L.sigma1.upper[j]);
        const double s2_new = std::clamp(s2[j] + ts * L.sigma2.gain[j] * phi[j] * qdot[j],
                                         L.sigma2.lower[j], L.sigma2.upper[j]);
        th[j] = std::clamp(th[j] + ts * L.theta.gain[j] * phi[j] * theta_reg, L.theta.lower[j],
                           L.theta.upper[j]);
        zhat[j] = a_obs[j] * ts <= 1e-9 ? zhat[j] + ts * qdot[j]
                                        : zhat[j] * std::exp(-a_obs[j] * ts) + qdot[j] * (1 - std::exp(-a_obs[j] * ts)) / a_obs[j];
        s0[j] = s0_new, s1[j] = s1_new, s2[j] = s2_new;
        br[j] = std::clamp(br[j] + ts * L.b_right.gain[j] * phi[j] * delta[j], L.b_right.lower[j],
                           L.b_right.upper[j]);
        bl[j] = std::clamp(bl[j] + ts * L.b_left.gain[j] * phi[j] * (1 - delta[j]),
                           L.b_left.lower[j], L.b_left.upper[j]);
        mr[j] = std::clamp(mr[j] + ts * L.m_right.gain[j] * phi[j] * uc[j] * delta[j],
                           L.m_right.lower[j], L.m_right.upper[j]);
        ml[j] = std::clamp(ml[j] + ts * L.m_left.gain[j] * phi[j] * uc[j] * (1 - delta[j]),
                           L.m_left.lower[j], L.m_left.upper[j]);
      }
    }
    started = true;

    // --- plant over [t_k, t_k+1): RK4, 10 equal steps ---
    const double span = static_cast<double>(k + 1) * ts - t;
    const int steps = static_cast<int>(std::ceil(span / 1e-4 - 1e-9));
    const double h = span / steps;
    for (int step = 0; step < steps; ++step) {
      rhs(x, k1);
      rhs(x + 0.5 * h * k1, k2s);
      rhs(x + 0.5 * h * k2s, k3);
      rhs(x + h * k3, k4);
      x += (h / 6.0) * (k1 + 2.0 * k2s + 2.0 * k3 + k4);
    }
  }
  result.rms_rad = (sum / static_cast<double>(counted)).cwiseSqrt();
  return result;
}

}  // namespace blocksim::fused
