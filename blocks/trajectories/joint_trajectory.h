#pragma once
// JointTrajectory: what the reference blocks share — the qd and qd_dot outputs for n joints,
// computed from one evaluation of the trajectory per time.
#include <string>

#include "framework/leaf_system.h"

namespace blocksim {

struct JointReference {
  Vector qd;
  Vector qd_dot;
};

/// JointTrajectory   a source of qd(t), q̇d(t); a derived block gives DoEval(t)
///   outputs: qd [n] [rad or m], qd_dot [n] [rad/s or m/s]   (no direct feedthrough)
class JointTrajectory : public LeafSystem {
 public:
  int num_joints() const { return n_; }
  /// qd(t) and q̇d(t) into vectors of size n, without allocating.
  void Eval(double t, VectorRef qd, VectorRef qd_dot) const { DoEval(t, qd, qd_dot); }
  /// The same, returned (allocates: for tests and set-up, not for every sample).
  JointReference Eval(double t) const {
    JointReference r{Vector(n_), Vector(n_)};
    DoEval(t, VectorRef(r.qd.data(), n_), VectorRef(r.qd_dot.data(), n_));
    return r;
  }

 protected:
  JointTrajectory(int num_joints, std::string name) : LeafSystem(std::move(name)), n_(num_joints) {
    if (n_ < 1) ThrowInvalid("a trajectory needs at least one joint, got " + std::to_string(n_));
    DeclareOutputPort("qd", n_, &JointTrajectory::CalcQd, DirectFeedthrough::None());
    DeclareOutputPort("qd_dot", n_, &JointTrajectory::CalcQdDot, DirectFeedthrough::None());
    reference_ = DeclareCacheEntry(2 * n_, &JointTrajectory::CalcReference);
  }
  virtual void DoEval(double t, VectorRef qd, VectorRef qd_dot) const = 0;

 private:
  void CalcReference(const LeafContext& c, VectorRef qd_qd_dot) const {
    DoEval(c.time(), VectorRef(qd_qd_dot.data(), n_), VectorRef(qd_qd_dot.data() + n_, n_));
  }
  void CalcQd(const LeafContext& c, VectorRef y) const { y = c.cache(reference_).head(n_); }
  void CalcQdDot(const LeafContext& c, VectorRef y) const { y = c.cache(reference_).tail(n_); }
  int n_;
  int reference_;
};

}  // namespace blocksim
