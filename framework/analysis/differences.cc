#include "framework/analysis/differences.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "framework/format.h"

namespace blocksim::internal {

namespace {

// The relative rounding error of a value of f: a few units in the last place. A simulated
// period adds some per step; what is larger shows in the truncation estimate, erratic.
constexpr double kValueRounding = 16 * std::numeric_limits<double>::epsilon();

// One column tried with step h: D(h) and D(h/2) combined by Richardson extrapolation. Its error
// is truncation, |D(h) − D(h/2)|, plus rounding: values of magnitude m carry δ m each, so D(h)
// carries δ m / h, D(h/2) twice that, the combination (4 D(h/2) − D(h))/3 about 3 δ m / h.
// (Moré and Wild's noise estimators would measure δ; a bound from ε is enough to choose h.)
struct Trial {
  double h = 0;
  Vector column, truncation, rounding;
  double relative = std::numeric_limits<double>::infinity();  // largest error / largest entry
};

Trial TryStep(const std::function<Vector(const Vector&)>& f, const Vector& z, Eigen::Index i,
              double h) {
  Vector zp = z;
  auto at = [&](double offset) {
    zp[i] = z[i] + offset;
    Vector value = f(zp);
    zp[i] = z[i];
    return value;
  };
  const Vector plus = at(h), minus = at(-h), half_plus = at(h / 2), half_minus = at(-h / 2);
  const Vector coarse = (plus - minus) / (2 * h), fine = (half_plus - half_minus) / h;
  Trial t;
  t.h = h;
  t.column = (4 * fine - coarse) / 3;
  t.truncation = (coarse - fine).cwiseAbs();
  const Vector magnitude = plus.cwiseAbs()
                               .cwiseMax(minus.cwiseAbs())
                               .cwiseMax(half_plus.cwiseAbs())
                               .cwiseMax(half_minus.cwiseAbs());
  // A row that does not move at all is taken for a structural zero, unless no row moves: then
  // the whole column is below the values' rounding, and says so.
  const Eigen::Array<bool, Eigen::Dynamic, 1> moved =
      plus.array() != minus.array() || half_plus.array() != half_minus.array();
  t.rounding = 3 * kValueRounding * magnitude / h;
  if (moved.any()) t.rounding = moved.select(t.rounding, 0.0);
  if (t.column.size() == 0) {
    t.relative = 0;
  } else {
    const double scale = t.column.cwiseAbs().maxCoeff();
    t.relative = (t.truncation + t.rounding).maxCoeff() / (scale > 0 ? scale : 1.0);
  }
  if (!std::isfinite(t.relative)) t.relative = std::numeric_limits<double>::infinity();
  return t;
}

}  // namespace

// Each coordinate starts at the step relative_step · max(1, |z_i|) and moves by factors of 100,
// up to 10⁴ either way, towards the side that lowers the error: larger while rounding dominates
// (a change far below the values' magnitude: a set point of 30 on a 2.5e-6 effect), smaller
// while truncation does (a bristle's deflection, 1e-6, needs a step far below the unit one). It
// stops where the error stops falling, or once the error is a thousandth of the tolerance.
Differences CentralDifferences(const std::function<Vector(const Vector&)>& f, const Vector& z,
                               int rows, const LinearizeOptions& options) {
  Differences d{Matrix(rows, z.size()), Matrix(rows, z.size()), Matrix(rows, z.size())};
  const double good_enough = 1e-3 * options.tolerance;
  for (Eigen::Index i = 0; i < z.size(); ++i) {
    Trial best = TryStep(f, z, i, options.relative_step * std::max(1.0, std::abs(z[i])));
    if (best.relative > good_enough && rows > 0) {
      const bool rounding_dominates = best.rounding.maxCoeff() > best.truncation.maxCoeff();
      const double factor = rounding_dominates ? 100 : 1e-2;
      for (int move = 0; move < 2; ++move) {
        const double h = best.h * factor;
        if (!std::isfinite(z[i] + h) || !std::isfinite(z[i] - h)) break;
        Trial next = TryStep(f, z, i, h);
        if (!(next.relative < best.relative)) break;
        best = std::move(next);
        if (best.relative <= good_enough) break;
      }
    }
    d.value.col(i) = best.column;
    d.error.col(i) = best.truncation + best.rounding;
    d.rounding.col(i) = best.rounding;
  }
  return d;
}

// The largest relative error over the blocks of a model, and where; an untrusted entry whose
// error is mostly rounding is said to be.
void Judge(LinearModel& m, const Differences& d, const std::vector<Block>& blocks,
           const LinearizeOptions& options) {
  m.error_estimate = 0;
  for (const Block& b : blocks) {
    if (b.value->size() == 0) continue;
    const double scale = b.value->cwiseAbs().maxCoeff();
    const auto error = d.error.block(b.row0, b.col0, b.value->rows(), b.value->cols());
    Eigen::Index r = 0, c = 0;
    const double worst = error.maxCoeff(&r, &c) / (scale > 0 ? scale : 1.0);
    if (worst > m.error_estimate || m.worst_entry.empty()) {
      m.error_estimate = worst;
      m.worst_entry = std::string("d ") + b.row_what + " '" + (*b.rows)[r] + "' / d " + b.col_what +
                      " '" + (*b.cols)[c] + "'";
      if (worst > options.tolerance && d.rounding(b.row0 + r, b.col0 + c) > 0.5 * error(r, c))
        m.worst_entry += " (rounding: the change there is near the rounding of the values)";
    }
  }
  m.trusted = std::isfinite(m.error_estimate) && m.error_estimate <= options.tolerance;
}

// Differences at a point that is not finite are NaN or zero, never a derivative: refused, naming
// the first state or input entry that is not finite, and then the first value of f there.
void CheckFinitePoint(const char* what, const LinearModel& m, const Vector& f0,
                      const std::vector<std::string>& f_names) {
  auto refuse = [&](const std::string& entry, double v, const char* why) {
    throw std::invalid_argument(std::string(what) + ": " + entry + " = " + FormatNumber(v) + why);
  };
  for (Eigen::Index i = 0; i < m.x0.size(); ++i)
    if (!std::isfinite(m.x0[i]))
      refuse("state '" + m.state_names[i] + "'", m.x0[i], ": a linearization needs a finite point");
  for (Eigen::Index i = 0; i < m.u0.size(); ++i)
    if (!std::isfinite(m.u0[i]))
      refuse("input '" + m.input_names[i] + "'", m.u0[i], ": a linearization needs a finite point");
  for (Eigen::Index i = 0; i < f0.size(); ++i)
    if (!std::isfinite(f0[i]))
      refuse("'" + f_names[i] + "'", f0[i], " at the point: the system is not finite there");
}

}  // namespace blocksim::internal
