#pragma once
// DynamicsEngine: the rigid-body dynamics of a RobotDescription behind a plain interface
// (pointers to doubles): q̈ from (q, q̇, τ), M(q), C(q, q̇)q̇ + G(q), G(q) and the energy.
// Two engines implement it: SimbodyEngine (Simbody, the reference) and FeatherstoneEngine
// (the recursive O(n) algorithms in Eigen, many times faster). Standard types only: the C++17
// Simbody side implements it too.
//
// Thread safety: an engine is immutable; all scratch lives in a Workspace, one per context or
// thread. Every Calc gives NaN for a state or force that is not finite (never an exception).
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <memory>

namespace blocksim {

enum class Engine { kSimbody, kFeatherstone };

class DynamicsEngine {
 public:
  /// An engine's scratch (kinematics, vectors allocated once); opaque here.
  class Workspace {
   public:
    virtual ~Workspace() = default;
  };

  virtual ~DynamicsEngine() = default;
  virtual int num_joints() const = 0;
  virtual std::unique_ptr<Workspace> MakeWorkspace() const = 0;
  /// q̈ [n] from q, q̇ and the joint forces τ [n].
  virtual void CalcAccelerations(Workspace& w, const double* q, const double* qdot,
                                 const double* tau, double* qddot) const = 0;
  /// M(q) [n × n], column-major.
  virtual void CalcMassMatrix(Workspace& w, const double* q, double* m) const = 0;
  /// C(q, q̇) q̇ + G(q) [n]: the joint forces that hold the motion (q, q̇) at zero acceleration.
  virtual void CalcBias(Workspace& w, const double* q, const double* qdot, double* bias) const = 0;
  /// G(q) [n]: the bias at rest.
  virtual void CalcGravity(Workspace& w, const double* q, double* g) const = 0;
  /// Kinetic plus gravitational potential energy [J] (zero potential at the root's origin; the
  /// links welded to the root count, as in Simbody).
  virtual double CalcEnergy(Workspace& w, const double* q, const double* qdot) const = 0;
};

/// For the engines' Calc: when any of `inputs` (n values each) is not finite, fills `out`
/// (out_size values) with NaN and returns true. A diverged run then reads NaN everywhere, as
/// from the closed-form model, instead of a half-finite answer or an exception from deep inside.
inline bool FillNanUnlessFinite(std::initializer_list<const double*> inputs, int n, double* out,
                                int out_size) {
  for (const double* v : inputs) {
    if (!std::all_of(v, v + n, [](double x) { return std::isfinite(x); })) {
      std::fill(out, out + out_size, std::numeric_limits<double>::quiet_NaN());
      return true;
    }
  }
  return false;
}

}  // namespace blocksim
