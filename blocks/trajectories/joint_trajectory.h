#pragma once
// JointTrajectory: what the reference blocks share — the qd and qd_dot outputs, computed from
// one evaluation of the trajectory per time.
#include <string>

#include "framework/leaf_system.h"

namespace blocksim {

struct JointReference {
  Eigen::Vector2d qd;
  Eigen::Vector2d qd_dot;
};

/// JointTrajectory   a source of qd(t), q̇d(t); a derived block gives Eval(t)
///   outputs: qd [2] [rad], qd_dot [2] [rad/s]   (no direct feedthrough)
class JointTrajectory : public LeafSystem {
 public:
  virtual JointReference Eval(double t) const = 0;

 protected:
  explicit JointTrajectory(std::string name) : LeafSystem(std::move(name)) {
    DeclareOutputPort("qd", 2, &JointTrajectory::CalcQd, DirectFeedthrough::None());
    DeclareOutputPort("qd_dot", 2, &JointTrajectory::CalcQdDot, DirectFeedthrough::None());
    reference_ = DeclareCacheEntry(4, &JointTrajectory::CalcReference);
  }

 private:
  void CalcReference(const LeafContext& c, VectorRef qd_qd_dot) const {
    const JointReference r = Eval(c.time());
    qd_qd_dot << r.qd, r.qd_dot;
  }
  void CalcQd(const LeafContext& c, VectorRef y) const { y = c.cache(reference_).head<2>(); }
  void CalcQdDot(const LeafContext& c, VectorRef y) const { y = c.cache(reference_).tail<2>(); }
  int reference_;
};

}  // namespace blocksim
