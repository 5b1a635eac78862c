#include "framework/analysis/loop_margins.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "framework/diagram.h"
#include "framework/format.h"
#include "framework/leaf_system.h"
#include "framework/program.h"

namespace blocksim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// (zI − A)⁻¹ B at many z with one Schur decomposition A = U T U*: a triangular solve per z.
class Resolvent {
 public:
  Resolvent(const Matrix& A, const Matrix& B, const Matrix& C) {
    if (A.rows() == 0) {
      UB_.resize(0, B.cols());
      CU_.resize(C.rows(), 0);
      return;
    }
    Eigen::ComplexSchur<Eigen::MatrixXcd> schur(A.cast<std::complex<double>>());
    if (schur.info() != Eigen::Success)
      throw std::runtime_error("frequency response: the Schur decomposition did not converge");
    T_ = schur.matrixT();
    UB_ = schur.matrixU().adjoint() * B.cast<std::complex<double>>();
    CU_ = C.cast<std::complex<double>>() * schur.matrixU();
  }
  // C (zI − A)⁻¹ B
  Eigen::MatrixXcd At(std::complex<double> z) const {
    if (T_.rows() == 0) return Eigen::MatrixXcd::Zero(CU_.rows(), UB_.cols());
    Eigen::MatrixXcd zT = -T_;
    zT.diagonal().array() += z;
    return CU_ * zT.triangularView<Eigen::Upper>().solve(UB_);
  }

 private:
  Eigen::MatrixXcd T_, UB_, CU_;
};

Matrix Pick(const Matrix& m, const std::vector<int>& rows, const std::vector<int>& cols) {
  Matrix out(rows.size(), cols.size());
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < cols.size(); ++c) out(r, c) = m(rows[r], cols[c]);
  return out;
}

double WrapPi(double a) {  // into (−π, π]
  a = std::fmod(a + M_PI, 2 * M_PI);
  if (a < 0) a += 2 * M_PI;
  return a == 0 ? M_PI : a - M_PI;
}

// A root of g between lo and hi (g(lo), g(hi) of opposite signs), by bisection in log ω.
template <class G>
double Bisect(const G& g, double lo, double hi) {
  const bool lo_negative = g(lo) < 0;
  for (int i = 0; i < 60; ++i) {
    const double mid = std::sqrt(lo * hi);
    if ((g(mid) < 0) == lo_negative) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return std::sqrt(lo * hi);
}

void CheckGrid(const LoopTransfer& loop, const MarginOptions& o) {
  if (!(loop.period_s > 0)) throw std::invalid_argument("margins: the loop has no sample period");
  if (!(o.lowest_rad_s > 0) || !(o.lowest_rad_s < M_PI / loop.period_s))
    throw std::invalid_argument("MarginOptions.lowest_rad_s = " + FormatNumber(o.lowest_rad_s) +
                                ", must be in (0, pi/T)");
  if (o.num_frequencies < 2)
    throw std::invalid_argument(
        "MarginOptions.num_frequencies = " + std::to_string(o.num_frequencies) + ", must be >= 2");
}

void FillDisk(double alpha, double* low, double* high, double* phase_deg) {
  *low = alpha < 2 ? (2 - alpha) / (2 + alpha) : 0;
  *high = alpha < 2 ? (2 + alpha) / (2 - alpha) : kInf;
  *phase_deg = 2 * std::atan(alpha / 2) * 180 / M_PI;
}

}  // namespace

std::vector<int> HeldStates(const System& system, const Context& context, const OutputPort& port) {
  const OutputPort* leaf_port = &port;
  while (leaf_port->system().is_diagram())
    leaf_port =
        &static_cast<const Diagram&>(leaf_port->system()).GetExportedOutput(leaf_port->index());
  const auto& leaf = static_cast<const LeafSystem&>(leaf_port->system());
  const Program& p = system.program();
  const auto found = p.slot_of.find(&leaf);
  if (found == p.slot_of.end())
    throw std::invalid_argument("HeldStates: port " + port.FullName() + " is not inside " +
                                system.path());
  auto refuse = [&](const std::string& why) {
    throw std::invalid_argument("cannot break the loop at " + port.FullName() + ": " + why +
                                " (break it where a hold keeps the signal: a ZeroOrderHold's or a "
                                "DiscreteTimeDelay's output)");
  };
  if (!leaf.feedthrough_inputs(leaf_port->index()).empty() ||
      leaf.output_reads_time_or_state(leaf_port->index()))
    refuse("its value is not a held one (it reads inputs, time or continuous state)");
  const LeafSlot& slot = p.slots[found->second];
  auto probe = context.Clone();
  const Vector y0 = system.EvalOutput(*probe, port);
  std::vector<int> held(y0.size(), -1);
  // Each entry is moved by one ulp and put back exactly (x + 1 − 1 is not always x): an output
  // entry that takes the moved value exactly is a copy of it; any other change is not a hold.
  for (int k = 0; k < slot.xd.size; ++k) {
    const int entry = slot.xd.begin + k;
    const double saved = probe->discrete_state()[entry];
    const double moved = std::nextafter(saved, saved < 0 ? 0.0 : HUGE_VAL);
    probe->upd_discrete_state()[entry] = moved;
    const Vector y = system.EvalOutput(*probe, port);
    probe->upd_discrete_state()[entry] = saved;
    for (Eigen::Index j = 0; j < y.size(); ++j) {
      if (y[j] == y0[j] || (std::isnan(y[j]) && std::isnan(y0[j]))) continue;
      if (y[j] != moved || held[j] >= 0) refuse("its value is not a copy of its discrete state");
      held[j] = p.num_continuous + entry;
    }
  }
  for (int h : held)
    if (h < 0) refuse("an entry of it is not held in its discrete state");
  return held;
}

Eigen::MatrixXcd LoopTransfer::At(double omega_rad_s) const {
  return At(Vector::Constant(1, omega_rad_s))[0];
}

std::vector<Eigen::MatrixXcd> LoopTransfer::At(const Vector& omega_rad_s) const {
  const Resolvent r(A, B, C);
  std::vector<Eigen::MatrixXcd> out;
  out.reserve(omega_rad_s.size());
  for (double w : omega_rad_s) {
    const std::complex<double> z = std::polar(1.0, w * period_s);
    out.push_back(-(D.cast<std::complex<double>>() + r.At(z)) / z);
  }
  return out;
}

LoopTransfer LoopTransfer::Channel(int j) const {
  const int m = num_channels(), n = static_cast<int>(A.rows());
  if (j < 0 || j >= m)
    throw std::invalid_argument("LoopTransfer::Channel(" + std::to_string(j) + "): the loop has " +
                                std::to_string(m) + " channels");
  // The closed map over (w, h), with h_j alone left open.
  const Matrix full = ClosedLoopMap();
  std::vector<int> rest;
  for (int i = 0; i < n + m; ++i)
    if (i != n + j) rest.push_back(i);
  LoopTransfer one;
  one.period_s = period_s;
  one.A = Pick(full, rest, rest);
  one.B = Pick(full, rest, {n + j});
  one.C = Pick(full, {n + j}, rest);
  one.D = Pick(full, {n + j}, {n + j});
  one.channel_names = {channel_names.at(j)};
  for (int i : rest) one.state_names.push_back(i < n ? state_names.at(i) : channel_names.at(i - n));
  return one;
}

Matrix LoopTransfer::ClosedLoopMap() const {
  const Eigen::Index n = A.rows(), m = D.rows();
  Matrix full(n + m, n + m);
  full << A, B, C, D;
  return full;
}

LoopTransfer LoopTransfer::WithDelay(int samples) const {
  if (samples < 0)
    throw std::invalid_argument("LoopTransfer::WithDelay(" + std::to_string(samples) +
                                "): must be >= 0");
  if (samples == 0) return *this;
  // States (w, r_1 … r_d): r_1 ← C w + D h, r_k ← r_k−1, and the next held value is r_d.
  const Eigen::Index n = A.rows(), m = D.rows(), size = n + samples * m;
  LoopTransfer delayed = *this;
  delayed.A = Matrix::Zero(size, size);
  delayed.A.topLeftCorner(n, n) = A;
  delayed.A.block(n, 0, m, n) = C;
  for (int k = 1; k < samples; ++k) delayed.A.block(n + k * m, n + (k - 1) * m, m, m).setIdentity();
  delayed.B = Matrix::Zero(size, m);
  delayed.B.topRows(n) = B;
  delayed.B.middleRows(n, m) = D;
  delayed.C = Matrix::Zero(m, size);
  delayed.C.rightCols(m).setIdentity();
  delayed.D = Matrix::Zero(m, m);
  for (int k = 1; k <= samples; ++k)
    for (Eigen::Index j = 0; j < m; ++j)
      delayed.state_names.push_back("delay_" + std::to_string(k) + "[" + std::to_string(j) + "]");
  return delayed;
}

LoopTransfer BreakLoop(const LinearModel& map, const std::vector<int>& held) {
  if (!map.discrete()) throw std::invalid_argument("BreakLoop: the model is not a periodic map");
  const int nz = static_cast<int>(map.A.rows());
  std::vector<bool> is_held(nz, false);
  for (int h : held) {
    if (h < 0 || h >= nz)
      throw std::invalid_argument("BreakLoop: held state " + std::to_string(h) +
                                  " is not in the map");
    is_held[h] = true;
  }
  std::vector<int> rest;
  for (int i = 0; i < nz; ++i)
    if (!is_held[i]) rest.push_back(i);
  LoopTransfer loop;
  loop.period_s = map.period_s;
  loop.A = Pick(map.A, rest, rest);
  loop.B = Pick(map.A, rest, held);
  loop.C = Pick(map.A, held, rest);
  loop.D = Pick(map.A, held, held);
  for (int h : held) loop.channel_names.push_back(map.state_names.at(h));
  for (int i : rest) loop.state_names.push_back(map.state_names.at(i));
  return loop;
}

LoopTransfer BreakLoopAt(const System& system, const Context& context, const OutputPort& port,
                         double period_s, const PeriodicMapOptions& options) {
  const LinearModel map = LinearizePeriodicMap(system, context, period_s, options);
  return BreakLoop(map, HeldStates(system, context, port));
}

std::vector<Eigen::MatrixXcd> FrequencyResponse(const Matrix& A, const Matrix& B, const Matrix& C,
                                                const Matrix& D, const Vector& omega_rad_s,
                                                double period_s) {
  if (A.rows() != A.cols() || B.rows() != A.rows() || C.cols() != A.rows() ||
      D.rows() != C.rows() || D.cols() != B.cols())
    throw std::invalid_argument("FrequencyResponse: A " + std::to_string(A.rows()) + "x" +
                                std::to_string(A.cols()) + ", B " + std::to_string(B.rows()) + "x" +
                                std::to_string(B.cols()) + ", C " + std::to_string(C.rows()) + "x" +
                                std::to_string(C.cols()) + ", D " + std::to_string(D.rows()) + "x" +
                                std::to_string(D.cols()) + " do not fit");
  // 0 is the continuous response; anything else that is not a period must not become it.
  if (!(period_s >= 0) || !std::isfinite(period_s))
    throw std::invalid_argument("FrequencyResponse: period_s = " + FormatNumber(period_s) +
                                ", must be 0 (continuous) or a finite period > 0");
  const Resolvent r(A, B, C);
  std::vector<Eigen::MatrixXcd> out;
  out.reserve(omega_rad_s.size());
  for (double w : omega_rad_s) {
    const std::complex<double> z =
        period_s > 0 ? std::polar(1.0, w * period_s) : std::complex<double>(0, w);
    out.push_back(D.cast<std::complex<double>>() + r.At(z));
  }
  return out;
}

std::vector<Eigen::MatrixXcd> FrequencyResponse(const LinearModel& m, const Vector& omega_rad_s) {
  return FrequencyResponse(m.A, m.B, m.C, m.D, omega_rad_s, m.period_s);
}

Bode BodeOf(const std::vector<Eigen::MatrixXcd>& response, const Vector& omega, int output,
            int input) {
  if (response.size() != static_cast<std::size_t>(omega.size()))
    throw std::invalid_argument("BodeOf: " + std::to_string(response.size()) + " responses for " +
                                std::to_string(omega.size()) + " frequencies");
  for (const Eigen::MatrixXcd& g : response) {
    if (output < 0 || output >= g.rows() || input < 0 || input >= g.cols())
      throw std::out_of_range("BodeOf: entry (" + std::to_string(output) + ", " +
                              std::to_string(input) + ") of a " + std::to_string(g.rows()) + "x" +
                              std::to_string(g.cols()) + " response");
  }
  Bode b;
  b.omega_rad_s = omega;
  b.magnitude_db.resize(omega.size());
  b.phase_deg.resize(omega.size());
  double previous = 0;
  for (Eigen::Index k = 0; k < omega.size(); ++k) {
    const std::complex<double> g = response.at(k)(output, input);
    b.magnitude_db[k] = 20 * std::log10(std::abs(g));
    double phase = std::arg(g);
    if (k > 0) phase = previous + WrapPi(phase - previous);  // the branch nearest the last one
    b.phase_deg[k] = phase * 180 / M_PI;
    previous = phase;
  }
  return b;
}

Vector LogFrequencies(double low, double high, int n) {
  if (!(low > 0) || !(high > low) || n < 2)
    throw std::invalid_argument("LogFrequencies: needs 0 < low < high and n >= 2");
  Vector w(n);
  for (int k = 0; k < n; ++k) w[k] = low * std::pow(high / low, static_cast<double>(k) / (n - 1));
  return w;
}

LoopMargins Margins(const LoopTransfer& loop, const MarginOptions& options) {
  if (loop.num_channels() != 1)
    throw std::invalid_argument("Margins: the loop has " + std::to_string(loop.num_channels()) +
                                " channels; take one with LoopTransfer::Channel(j)");
  CheckGrid(loop, options);
  const double nyquist = M_PI / loop.period_s;
  const Resolvent r(loop.A, loop.B, loop.C);
  const double d = loop.D(0, 0);
  auto L = [&](double w) {
    const std::complex<double> z = std::polar(1.0, w * loop.period_s);
    return -(d + r.At(z)(0, 0)) / z;
  };
  const Vector omega = LogFrequencies(options.lowest_rad_s, nyquist, options.num_frequencies);
  std::vector<std::complex<double>> values(omega.size());
  for (Eigen::Index k = 0; k < omega.size(); ++k) values[k] = L(omega[k]);

  LoopMargins m;
  m.closed_loop_stable = AssessStability(loop.ClosedLoopMap().eigenvalues(), true).stable;
  // Gain crossovers |L| = 1: phase and delay margins.
  m.phase_margin_deg = m.delay_margin_s = kInf;
  m.gain_crossover_rad_s = kNaN;
  auto excess_gain = [&](double w) { return std::abs(L(w)) - 1; };
  for (Eigen::Index k = 0; k + 1 < omega.size(); ++k) {
    const double a = std::abs(values[k]) - 1, b = std::abs(values[k + 1]) - 1;
    if ((a < 0) == (b < 0)) continue;
    const double wc = Bisect(excess_gain, omega[k], omega[k + 1]);
    const double pm = WrapPi(std::arg(L(wc)) + M_PI);  // the angle from −1
    const double delay = (pm >= 0 ? pm : pm + 2 * M_PI) / wc;
    if (pm * 180 / M_PI < m.phase_margin_deg) {
      m.phase_margin_deg = pm * 180 / M_PI;
      m.gain_crossover_rad_s = wc;
    }
    m.delay_margin_s = std::min(m.delay_margin_s, delay);
  }
  // Phase crossovers (L real and negative): gain margins. L(π/T) is real.
  m.gain_margin = kInf;
  m.gain_reduction_margin = 0;
  m.phase_crossover_rad_s = kNaN;
  auto take = [&](double w) {
    const std::complex<double> l = L(w);
    if (!(l.real() < 0)) return;
    const double factor = -1 / l.real();
    if (factor > 1 && factor < m.gain_margin) {
      m.gain_margin = factor;
      m.phase_crossover_rad_s = w;
    } else if (factor < 1) {
      m.gain_reduction_margin = std::max(m.gain_reduction_margin, factor);
    }
  };
  auto imag = [&](double w) { return L(w).imag(); };
  // The last interval ends at π/T, where Im L is 0 up to rounding: that crossing is taken once,
  // exactly, after the loop.
  for (Eigen::Index k = 0; k + 2 < omega.size(); ++k) {
    if ((values[k].imag() < 0) != (values[k + 1].imag() < 0))
      take(Bisect(imag, omega[k], omega[k + 1]));
  }
  take(nyquist);
  // The balanced disk margin.
  double worst = 0;
  for (const auto& l : values) worst = std::max(worst, std::abs((1.0 - l) / (1.0 + l)));
  m.disk_margin = m.closed_loop_stable ? 2 / worst : 0;
  FillDisk(m.disk_margin, &m.disk_gain_low, &m.disk_gain_high, &m.disk_phase_deg);
  return m;
}

DiskMargin MimoDiskMargin(const LoopTransfer& loop, const MarginOptions& options) {
  CheckGrid(loop, options);
  const Vector omega =
      LogFrequencies(options.lowest_rad_s, M_PI / loop.period_s, options.num_frequencies);
  const std::vector<Eigen::MatrixXcd> L = loop.At(omega);
  const Eigen::Index m = loop.num_channels();
  const Eigen::MatrixXcd I = Eigen::MatrixXcd::Identity(m, m);
  DiskMargin disk;
  double worst = 0;
  for (std::size_t k = 0; k < L.size(); ++k) {
    const Eigen::MatrixXcd S_minus_T = (I - L[k]) * (I + L[k]).inverse();
    const double sigma = Eigen::JacobiSVD<Eigen::MatrixXcd>(S_minus_T).singularValues()[0];
    if (sigma > worst) {
      worst = sigma;
      disk.worst_rad_s = omega[k];
    }
  }
  const bool stable = AssessStability(loop.ClosedLoopMap().eigenvalues(), true).stable;
  disk.alpha = stable ? 2 / worst : 0;
  FillDisk(disk.alpha, &disk.gain_low, &disk.gain_high, &disk.phase_deg);
  return disk;
}

}  // namespace blocksim
