#include "multibody/robot_description.h"

#include <Eigen/Dense>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace blocksim {

std::string JointTypeName(JointType type) {
  switch (type) {
    case JointType::kRevolute:
      return "revolute";
    case JointType::kContinuous:
      return "continuous";
    case JointType::kPrismatic:
      return "prismatic";
    case JointType::kFixed:
      return "fixed";
  }
  return "unknown";
}

int RobotDescription::num_joints() const { return static_cast<int>(movable_joints().size()); }

std::vector<const JointDescription*> RobotDescription::movable_joints() const {
  std::vector<const JointDescription*> movable;
  for (const JointDescription& j : joints) {
    if (j.is_movable()) movable.push_back(&j);
  }
  return movable;
}

const LinkDescription* RobotDescription::FindLink(const std::string& link_name) const {
  for (const LinkDescription& l : links) {
    if (l.name == link_name) return &l;
  }
  return nullptr;
}

LinkDescription* RobotDescription::FindLink(const std::string& link_name) {
  return const_cast<LinkDescription*>(std::as_const(*this).FindLink(link_name));
}

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

Matrix3d ToMatrix(const Mat3& m) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(m.data());
}
Mat3 ToArray(const Matrix3d& m) {
  Mat3 a;
  Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(a.data()) = m;
  return a;
}

std::string Num(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

bool AllFinite(const double* v, int n) {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

}  // namespace

void RobotDescription::AddPointMass(const std::string& link, const Vec3& point_m, double mass_kg) {
  LinkDescription* l = FindLink(link);
  if (!l) throw std::invalid_argument(source + ": AddPointMass: no link named '" + link + "'");
  if (!(mass_kg >= 0) || !std::isfinite(mass_kg)) {
    throw std::invalid_argument(source + ": AddPointMass on link '" + link + "': mass " +
                                Num(mass_kg) + " kg, must be >= 0");
  }
  if (mass_kg == 0) return;
  const double m0 = l->mass_kg, m = m0 + mass_kg;
  const Vector3d c0 = Vector3d(l->com_m.data()), p(point_m.data());
  const Vector3d c = (m0 * c0 + mass_kg * p) / m;
  // Parallel axes: each part's inertia moved from its own centre to the new one.
  auto shift = [](double mass, const Vector3d& d) {
    return Matrix3d(mass * (d.squaredNorm() * Matrix3d::Identity() - d * d.transpose()));
  };
  const Matrix3d inertia = ToMatrix(l->inertia_kg_m2) + shift(m0, c0 - c) + shift(mass_kg, p - c);
  l->mass_kg = m;
  l->com_m = {c[0], c[1], c[2]};
  l->inertia_kg_m2 = ToArray(inertia);
}

namespace {
// Bounds far beyond any arm, below which the dynamics stay well inside doubles.
constexpr double kMaxMassKg = 1e6, kMaxInertiaKgM2 = 1e6, kMaxLengthM = 1e3;

// The checks of one link: its mass, centre of mass and inertia (`fail` throws naming the file).
template <class Fail>
void CheckLink(const LinkDescription& l, Fail fail) {
  const std::string who = "link '" + l.name + "': ";
  if (!std::isfinite(l.mass_kg) || l.mass_kg < 0)
    fail(who + "mass " + Num(l.mass_kg) + " kg, must be >= 0");
  // Magnitudes no arm has, whose products (m·d² in the parallel-axis shifts) leave doubles.
  if (l.mass_kg > kMaxMassKg)
    fail(who + "mass " + Num(l.mass_kg) + " kg is above " + Num(kMaxMassKg) + " kg");
  if (Vector3d(l.com_m.data()).cwiseAbs().maxCoeff() > kMaxLengthM)
    fail(who + "centre of mass more than " + Num(kMaxLengthM) + " m from the link frame");
  if (ToMatrix(l.inertia_kg_m2).cwiseAbs().maxCoeff() > kMaxInertiaKgM2)
    fail(who + "inertia above " + Num(kMaxInertiaKgM2) + " kg m^2");
  if (!AllFinite(l.com_m.data(), 3)) fail(who + "centre of mass is not finite");
  if (!AllFinite(l.inertia_kg_m2.data(), 9)) fail(who + "inertia is not finite");
  const Matrix3d inertia = ToMatrix(l.inertia_kg_m2);
  const double scale = std::max(1e-300, inertia.cwiseAbs().maxCoeff());
  if ((inertia - inertia.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
    fail(who + "inertia is not symmetric");
  const Vector3d principal =
      Eigen::SelfAdjointEigenSolver<Matrix3d>(inertia).eigenvalues();  // ascending
  const double tol = 1e-12 * scale;
  if (principal[0] < -tol) {
    fail(who + "inertia is not positive semi-definite (smallest principal moment " +
         Num(principal[0]) + " kg m^2)");
  }
  if (principal[0] + principal[1] < principal[2] - tol) {
    fail(who + "inertia breaks the triangle inequality (principal moments " + Num(principal[0]) +
         ", " + Num(principal[1]) + ", " + Num(principal[2]) +
         " kg m^2: the two smaller must sum to at least the largest)");
  }
  if (l.mass_kg == 0 && principal[2] > tol) fail(who + "has rotational inertia but no mass");
}

// The checks of one joint's own numbers: its origin, axis and limits.
template <class Fail>
void CheckJointNumbers(const JointDescription& j, Fail fail) {
  const std::string who = "joint '" + j.name + "': ";
  if (!AllFinite(j.origin_xyz_m.data(), 3) || !AllFinite(j.origin_rotation.data(), 9))
    fail(who + "origin is not finite");
  if (Vector3d(j.origin_xyz_m.data()).cwiseAbs().maxCoeff() > kMaxLengthM)
    fail(who + "origin more than " + Num(kMaxLengthM) + " m from its parent's frame");
  const Matrix3d r = ToMatrix(j.origin_rotation);
  if ((r.transpose() * r - Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-9 ||
      r.determinant() < 0)
    fail(who + "origin rotation is not a rotation");
  if (j.is_movable()) {
    const double norm = Vector3d(j.axis.data()).norm();
    if (!std::isfinite(norm) || std::abs(norm - 1) > 1e-9)
      fail(who + "axis must be a unit vector (norm " + Num(norm) + ")");
  }
  const JointLimits& lim = j.limits;
  if (!AllFinite(&lim.lower, 1) || !AllFinite(&lim.upper, 1) || !std::isfinite(lim.effort) ||
      !std::isfinite(lim.velocity)) {
    fail(who + "limits are not finite");
  }
  if (lim.has_position_limits && lim.lower > lim.upper)
    fail(who + "lower limit " + Num(lim.lower) + " > upper limit " + Num(lim.upper));
  if (lim.effort < 0 || lim.velocity < 0) fail(who + "effort and velocity limits must be >= 0");
}

}  // namespace

void RobotDescription::Validate() const {
  const std::string where = source.empty() ? "robot '" + name + "'" : source;
  auto fail = [&](const std::string& what) { throw std::invalid_argument(where + ": " + what); };

  std::map<std::string, const LinkDescription*> by_name;
  for (const LinkDescription& l : links) {
    if (l.name.empty()) fail("a link without a name");
    if (!by_name.emplace(l.name, &l).second) fail("link '" + l.name + "' is defined twice");
    CheckLink(l, fail);
  }
  if (!AllFinite(gravity_m_s2.data(), 3)) fail("gravity is not finite");
  if (!by_name.count(root_link)) fail("root link '" + root_link + "' is not defined");

  // The tree: each joint's parent must already be placed (root, or the child of an earlier joint).
  std::set<std::string> placed{root_link};
  std::set<std::string> joint_names;
  for (const JointDescription& j : joints) {
    const std::string who = "joint '" + j.name + "': ";
    if (j.name.empty()) fail("a joint without a name");
    if (!joint_names.insert(j.name).second) fail("joint '" + j.name + "' is defined twice");
    if (!by_name.count(j.parent)) fail(who + "parent link '" + j.parent + "' is not defined");
    if (!by_name.count(j.child)) fail(who + "child link '" + j.child + "' is not defined");
    if (j.child == root_link) fail(who + "moves the root link '" + root_link + "' (a closed loop)");
    if (placed.count(j.child))
      fail(who + "link '" + j.child + "' already has a parent (a closed loop)");
    if (!placed.count(j.parent))
      fail(who + "parent link '" + j.parent + "' is not connected to the root yet");
    placed.insert(j.child);
    CheckJointNumbers(j, fail);
  }
  for (const LinkDescription& l : links) {
    if (!placed.count(l.name))
      fail("link '" + l.name + "' is not connected to the root link '" + root_link + "'");
  }

  // A movable joint whose subtree has no mass has a zero row in the mass matrix.
  std::map<std::string, double> subtree_mass;
  for (const LinkDescription& l : links) subtree_mass[l.name] = l.mass_kg;
  for (auto it = joints.rbegin(); it != joints.rend(); ++it)
    subtree_mass[it->parent] += subtree_mass[it->child];
  for (const JointDescription& j : joints) {
    if (j.is_movable() && subtree_mass[j.child] == 0) {
      fail("joint '" + j.name + "' moves only massless links (from '" + j.child +
           "' on): its mass matrix would be singular");
    }
  }
}

}  // namespace blocksim
