#include "framework/analysis/differences.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "framework/format.h"

namespace blocksim::internal {

// The Jacobian of f at z by central differences, with h and h/2 combined by Richardson
// extrapolation; `error` gets |D(h) − D(h/2)| per entry, the estimate of the error left. Each
// coordinate tries steps relative_step · max(1, |z_i|) · {1, 1e-2, 1e-4} and keeps the one whose
// column has the smallest relative error: a state whose scale is far below 1 (a bristle's
// deflection, 1e-6) needs a step far below the unit one.
Matrix CentralDifferences(const std::function<Vector(const Vector&)>& f, const Vector& z, int rows,
                          double relative_step, Matrix* error) {
  Matrix J(rows, z.size());
  error->resize(rows, z.size());
  Vector zp = z;
  auto difference = [&](Eigen::Index i, double h) {
    zp[i] = z[i] + h;
    const Vector plus = f(zp);
    zp[i] = z[i] - h;
    const Vector minus = f(zp);
    zp[i] = z[i];
    return Vector((plus - minus) / (2 * h));
  };
  for (Eigen::Index i = 0; i < z.size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (double shrink : {1.0, 1e-2, 1e-4}) {
      const double h = relative_step * std::max(1.0, std::abs(z[i])) * shrink;
      const Vector coarse = difference(i, h), fine = difference(i, h / 2);
      const Vector column = (4 * fine - coarse) / 3, err = (coarse - fine).cwiseAbs();
      const double scale = column.size() ? column.cwiseAbs().maxCoeff() : 0;
      const double relative = err.size() ? err.maxCoeff() / (scale > 0 ? scale : 1.0) : 0;
      if (relative < best) {
        best = relative;
        J.col(i) = column;
        error->col(i) = err;
      }
      if (relative <= 1e-10) break;  // as good as differences get
    }
  }
  return J;
}

// The largest relative error over the blocks of a model, and where.
void Judge(LinearModel& m, const std::vector<Block>& blocks, const LinearizeOptions& options) {
  m.error_estimate = 0;
  for (const Block& b : blocks) {
    if (b.value->size() == 0) continue;
    const double scale = b.value->cwiseAbs().maxCoeff();
    Eigen::Index r = 0, c = 0;
    const double worst = b.error->maxCoeff(&r, &c) / (scale > 0 ? scale : 1.0);
    if (worst > m.error_estimate || m.worst_entry.empty()) {
      m.error_estimate = worst;
      m.worst_entry = std::string("d ") + b.row_what + " '" + (*b.rows)[r] + "' / d " + b.col_what +
                      " '" + (*b.cols)[c] + "'";
    }
  }
  m.trusted = m.error_estimate <= options.tolerance;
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
