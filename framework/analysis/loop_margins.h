#pragma once
// A sampled-data loop broken at a held signal, its loop transfer L(z), frequency responses and
// stability margins.
//
// Breaking the loop: a sampled loop's signal is one number per sample where a hold keeps it (a
// ZOH's output, a delay's output). Over one period the loop's map (LinearizePeriodicMap, states
// z = (w, h) with h the held values) is
//
//   w(k+1) = A w(k) + B h(k)        the plant, the controller and every other state
//   h(k+1) = C w(k) + D h(k)        the next held value: what the controller computed
//
// so cutting the wire at the hold leaves the loop transfer, from the value held to the value
// that would be held next, in the negative-feedback convention
//
//   L(z) = −z⁻¹ (D + C (zI − A)⁻¹ B),    closed loop: h = −L h,   det(I + L(z)) = 0 at its
//   multipliers.
//
// At a ZOH in front of a plant this is the plant's exact ZOH discretisation times the controller.
#include <complex>
#include <string>
#include <vector>

#include "framework/analysis/linearize.h"

namespace blocksim {

/// The indices in z (LinearizePeriodicMap's state: continuous, then discrete) of the held values
/// behind `port`, an output of a leaf inside `system` whose value is its own discrete state (it
/// reads neither inputs, time nor continuous state): a ZOH's or a delay's output. Anything else
/// throws naming the port and why.
std::vector<int> HeldStates(const System& system, const Context& context, const OutputPort& port);

struct LoopTransfer {
  Matrix A, B, C, D;  // as above: w(k+1) = A w + B h, h(k+1) = C w + D h
  double period_s = 0;
  std::vector<std::string> channel_names;  // the held values: "zoh.held[0]"
  std::vector<std::string> state_names;    // of w

  int num_channels() const { return static_cast<int>(D.rows()); }
  /// L(e^{jωT}): channels × channels.
  Eigen::MatrixXcd At(double omega_rad_s) const;
  /// At() at every frequency (one Schur decomposition for all).
  std::vector<Eigen::MatrixXcd> At(const Vector& omega_rad_s) const;
  /// The loop of channel j alone, every other channel closed (loop-at-a-time): 1 × 1.
  LoopTransfer Channel(int j) const;
  /// The closed loop's map [A B; C D]: its multipliers are the loop's.
  Matrix ClosedLoopMap() const;
  /// The same loop with `samples` more samples of delay in every channel: L(z) z^−samples (a
  /// register per sample and channel, named "delay_k[j]").
  LoopTransfer WithDelay(int samples) const;
};

/// Splits a periodic map (LinearizePeriodicMap) at the held states `held` (HeldStates).
LoopTransfer BreakLoop(const LinearModel& periodic_map, const std::vector<int>& held);
/// LinearizePeriodicMap, then BreakLoop at HeldStates(port).
LoopTransfer BreakLoopAt(const System& system, const Context& context, const OutputPort& port,
                         double period_s, const PeriodicMapOptions& options = {});

/// G(jω) = C (jωI − A)⁻¹ B + D (period_s = 0), or G(e^{jωT}) = C (e^{jωT} I − A)⁻¹ B + D
/// (period_s = T > 0), at every ω: outputs × inputs each.
std::vector<Eigen::MatrixXcd> FrequencyResponse(const Matrix& A, const Matrix& B, const Matrix& C,
                                                const Matrix& D, const Vector& omega_rad_s,
                                                double period_s = 0);
/// The same for a LinearModel (its period).
std::vector<Eigen::MatrixXcd> FrequencyResponse(const LinearModel& model,
                                                const Vector& omega_rad_s);

/// Bode data of one entry of a frequency response: magnitude in dB and phase in degrees,
/// unwrapped along ω (continuous from the first frequency's principal value).
struct Bode {
  Vector omega_rad_s, magnitude_db, phase_deg;
};
Bode BodeOf(const std::vector<Eigen::MatrixXcd>& response, const Vector& omega_rad_s,
            int output = 0, int input = 0);

/// n frequencies spaced logarithmically from `low` to `high` rad/s.
Vector LogFrequencies(double low_rad_s, double high_rad_s, int n);

struct MarginOptions {
  /// The frequency grid the crossings are searched on, up to the Nyquist frequency π/T; each
  /// crossing is then refined by bisection on L itself.
  double lowest_rad_s = 1e-2;
  int num_frequencies = 4000;
};

/// The classical margins of a single loop L (1 × 1), loop-at-a-time, and its disk margin.
struct LoopMargins {
  /// The loop gain may grow by this factor before a phase crossover reaches −1 (inf: none).
  double gain_margin = 0;
  /// … or shrink to this factor (0: any reduction is fine).
  double gain_reduction_margin = 0;
  double phase_crossover_rad_s = 0;  // of gain_margin (NaN: none)
  /// The least phase margin over the gain crossovers |L| = 1 (inf: |L| < 1 everywhere).
  double phase_margin_deg = 0;
  double gain_crossover_rad_s = 0;  // of phase_margin_deg (NaN: none)
  /// The smallest pure delay that makes the loop marginal: min over crossovers of PM/ω_c. A delay
  /// of d samples in the loop lowers it by exactly d·T.
  double delay_margin_s = 0;
  /// The balanced disk margin α = 2 / max_ω |(1 − L)/(1 + L)|: simultaneous gain and phase
  /// changes inside the disk keep the loop stable; its gain range and phase below.
  double disk_margin = 0;
  double disk_gain_low = 0, disk_gain_high = 0, disk_phase_deg = 0;
  /// Every multiplier of the closed loop inside the unit circle, but neutral ones
  /// (AssessStability); the disk margin is 0 otherwise.
  bool closed_loop_stable = false;
};
LoopMargins Margins(const LoopTransfer& loop, const MarginOptions& options = {});

/// The MIMO disk margin of all channels at once: α = 2 / max_ω σ̄((I − L)(I + L)⁻¹). With one
/// full complex perturbation it is exact; for independent perturbations per channel it is a lower
/// bound (σ̄ ≥ μ), so the loop tolerates at least these simultaneous changes in every channel.
struct DiskMargin {
  double alpha = 0;
  double gain_low = 0, gain_high = 0, phase_deg = 0;
  double worst_rad_s = 0;  // where the bound is reached
};
DiskMargin MimoDiskMargin(const LoopTransfer& loop, const MarginOptions& options = {});

}  // namespace blocksim
