#pragma once
// Linearization of any system about the point its context holds, and of a sampled-data loop over
// one sample period, by central differences (no derivative code in any block):
//
//   Linearize(system, context)             ẋ = f(x, u), y = g(x, u)     → A, B, C, D (continuous)
//                                          x⁺ = f(x, u) (one periodic update) → A, B, C, D
//                                          (discrete)
//   LinearizePeriodicMap(diagram, context, T)   z(t_k + T) = F(z(t_k), u)  → Φ = ∂F/∂z, ∂F/∂u
//
// z is the whole state, continuous then discrete (delays, held values, filters, estimates), and F
// is taken through the Simulator itself: every event, hold and integrator step of the period is in
// it. Its eigenvalues are the loop's multipliers (Modes): the loop is stable when all lie inside
// the unit circle. About a point of a tracking run (not an equilibrium, not a periodic orbit) the
// map over one period gives the local, frozen-time picture of the loop there: how a small
// deviation grows or decays over the next periods, not a proof of stability over the run.
//
// A block that is not differentiable at the point (a quantizer, a saturation at its limit, a
// deadzone at its edge) shows as an untrusted result: the Richardson check compares steps h and
// h/2 and reports the largest difference.
#include <complex>
#include <string>
#include <vector>

#include "framework/simulator.h"
#include "framework/types.h"

namespace blocksim {

struct LinearizeOptions {
  /// The central difference's step for coordinate i: relative_step · max(1, |x_i|).
  double relative_step = 1e-5;
  /// A result is trusted when the Richardson estimate of its error, relative to the largest entry
  /// of the matrix it is in, is at most this.
  double tolerance = 1e-6;
};

/// A linear model about the point (x0, u0):
///   continuous (period_s = 0):  ẋ ≈ f0 + A (x − x0) + B (u − u0)
///   discrete (period_s > 0):    x(k+1) ≈ f0 + A (x(k) − x0) + B (u(k) − u0)
///                               y ≈ y0 + C (x − x0) + D (u − u0)
/// f0 is ẋ, or the next state, at the point: the affine form (Drake's
/// FirstOrderTaylorApproximation). At an equilibrium (f0 = 0, or f0 = x0) it is the usual A, B, C,
/// D.
struct LinearModel {
  Matrix A, B, C, D;
  double period_s = 0;
  /// When it is taken: the context's time, or for a periodic map t_k, the loop's first sample at
  /// or after the context's time (a context in the middle of a sample is taken to the next one).
  double time_s = 0;
  Vector x0, u0, y0, f0;
  /// "plant/arm.q[0]", "controller/xi2_filter.xi[1]": the leaf's path in the system and the
  /// state's name (LeafSystem::continuous_state_name), entries indexed from 0.
  std::vector<std::string> state_names;
  std::vector<std::string> input_names, output_names;  // "port[0]"
  /// The Richardson estimate of the largest error, relative to the largest entry of its matrix;
  /// where it is; and whether it is within LinearizeOptions::tolerance.
  double error_estimate = 0;
  std::string worst_entry;
  bool trusted = true;

  bool discrete() const { return period_s > 0; }
  /// How far the point is from an equilibrium: the largest |ẋ_i| (continuous) or |x_i(k+1) −
  /// x_i(k)| (discrete), and the name of that state.
  double EquilibriumMiss(std::string* state = nullptr) const;
  /// Throws std::runtime_error naming the state that misses most, and by how much, when the miss
  /// exceeds `tolerance`.
  void CheckEquilibrium(double tolerance) const;
};

/// Linearizes a system with continuous state only, or with discrete state and one periodic
/// update (one period and offset), at the context's time, state and fixed inputs. `inputs` and
/// `outputs` name the system's ports that make u and y (empty: all of them, in order); every
/// input must be fixed in the context. A system with both continuous state and periodic updates
/// is a sampled-data loop: use LinearizePeriodicMap.
LinearModel Linearize(const System& system, const Context& context,
                      const std::vector<std::string>& inputs = {},
                      const std::vector<std::string>& outputs = {},
                      const LinearizeOptions& options = {});

struct PeriodicMapOptions {
  LinearizeOptions differences;
  SimulatorConfig simulator;  // the scheme the map integrates with: the run's
  /// Input ports of the system held over the period, whose values make u (B = ∂F/∂u); none by
  /// default.
  std::vector<std::string> inputs;
};

/// The map over one period T from just after the events at the context's time t_k (they are
/// handled first, as a Simulator would) to just after those at t_k + T: x0 is z(t_k⁺), f0 =
/// F(x0), A = Φ = ∂F/∂z, B = ∂F/∂u, no outputs. T must be a multiple of every event period of the
/// loop that matters (the controller's), so that the map is the same at every t_k of a periodic
/// loop. Every input must be fixed in the context.
LinearModel LinearizePeriodicMap(const System& system, const Context& context, double period_s,
                                 const PeriodicMapOptions& options = {});

/// The nonlinear map itself: z after `periods` periods of T from z(t_k⁺) = z0, with t_k and the
/// start as LinearizePeriodicMap takes them from `context`. What a linearization is checked
/// against: a small deviation from x0 should evolve as A^periods says.
Vector AdvancePeriodicMap(const System& system, const Context& context, double period_s,
                          const Vector& z0, int periods, const SimulatorConfig& simulator = {});

/// The names of z's entries, continuous then discrete, as LinearModel::state_names.
std::vector<std::string> StateNames(const System& system);

/// Multipliers within this of 1 (poles within it of 0) are neutral: states that integrate and
/// that nothing at the point drives back, such as an adaptive law's weights for fuzzy rules not
/// active there (differences put those within 1e-11 of 1), or estimates so weakly coupled that
/// their time constant exceeds 1000 samples × 1000 (|ln λ| < 1e-6): over any run they neither
/// decay nor grow, and differences resolve the multipliers only to about 1e-8.
constexpr double kNeutralTolerance = 1e-6;

/// One eigenvalue of a model, with what it means.
struct Mode {
  std::complex<double> eigenvalue;  // of A: a multiplier λ (discrete) or a pole s (continuous)
  /// The continuous equivalent: ln(λ)/T (discrete; real part −inf for λ = 0), or the pole itself.
  std::complex<double> s;
  double magnitude = 0;         // |λ| (discrete) or Re s (continuous): the stability measure
  double frequency_hz = 0;      // |Im s| / 2π
  bool conjugate_pair = false;  // listed once, with Im ≥ 0
  bool neutral = false;         // within kNeutralTolerance of 1 (of 0)
  /// The states the mode lives in: participation factors |v_i w_i| (v the right and w the left
  /// eigenvector, so the units of the states cancel), normalised to sum to 1, largest first,
  /// those above the share asked for.
  std::vector<std::pair<std::string, double>> states;
};

/// The model's modes, the neutral ones last, the others least stable first (largest |λ|, or
/// largest Re s), each conjugate pair once; the states listed are those with at least `min_share`
/// of a mode.
std::vector<Mode> Modes(const LinearModel& model, double min_share = 0.05);

struct Stability {
  double spectral_radius = 0;  // max |λ| (discrete) or max Re s (continuous), over all
  double loop_radius = 0;      // the same over the modes that are not neutral
  int num_neutral = 0;
  /// Every mode that is not neutral decays (loop_radius < 1, or < 0), and none grows by more
  /// than the tolerance: stable, with the neutral states staying where they are.
  bool stable = false;
};
/// The stability of eigenvalues `lambda`: multipliers (discrete) or poles (continuous).
Stability AssessStability(const Eigen::VectorXcd& lambda, bool discrete);
Stability AssessStability(const LinearModel& model);
/// max |λ| of A (discrete) or max Re λ (continuous).
double StabilityMeasure(const LinearModel& model);
/// AssessStability(model).stable.
bool IsStable(const LinearModel& model);

}  // namespace blocksim
