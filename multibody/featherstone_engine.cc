#include "multibody/featherstone_engine.h"

#include <map>
#include <string>

namespace blocksim {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Inertia = FeatherstoneEngine::Inertia;
using Body = FeatherstoneEngine::Body;

// [p×]: the matrix of p × (·).
Matrix3d CrossMatrix(const Vector3d& p) {
  Matrix3d m;
  m << 0, -p[2], p[1], p[2], 0, -p[0], -p[1], p[0], 0;
  return m;
}

Matrix3d ToMatrix(const Mat3& m) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(m.data());
}
Vector3d ToVector(const Vec3& v) { return {v[0], v[1], v[2]}; }

// A spatial vector in world coordinates, about the world's origin, as two 3-vectors. A motion
// (velocity, acceleration): angular, and linear of the body point passing the origin. A force:
// the moment about the origin, and the force. With every quantity in one frame, the algorithms
// need no transform between bodies: a parent adds its children's terms as they are.
struct Spatial {
  Vector3d angular = Vector3d::Zero(), linear = Vector3d::Zero();
  Spatial operator+(const Spatial& o) const { return {angular + o.angular, linear + o.linear}; }
  Spatial& operator+=(const Spatial& o) {
    angular += o.angular;
    linear += o.linear;
    return *this;
  }
  Spatial operator*(double s) const { return {angular * s, linear * s}; }
  double dot(const Spatial& o) const { return angular.dot(o.angular) + linear.dot(o.linear); }
};

// The small operations below are forced inline: called a few times per body and evaluation,
// as calls they cost a quarter of a 2-joint evaluation (measured: bench/arm_bench).

// v ×m m, the rate of change of motion m carried by velocity v.
[[gnu::always_inline]] inline Spatial CrossMotion(const Spatial& v, const Spatial& m) {
  return {v.angular.cross(m.angular), v.angular.cross(m.linear) + v.linear.cross(m.angular)};
}

// v ×f f, the same for a force.
[[gnu::always_inline]] inline Spatial CrossForce(const Spatial& v, const Spatial& f) {
  return {v.angular.cross(f.angular) + v.linear.cross(f.linear), v.angular.cross(f.linear)};
}

// The momentum of a rigid body moving with v.
[[gnu::always_inline]] inline Spatial Times(const Inertia& inertia, const Spatial& v) {
  return {inertia.about_origin * v.angular + inertia.first_moment.cross(v.linear),
          inertia.mass * v.linear - inertia.first_moment.cross(v.angular)};
}

Inertia& operator+=(Inertia& a, const Inertia& b) {
  a.mass += b.mass;
  a.first_moment += b.first_moment;
  a.about_origin += b.about_origin;
  return a;
}

// A frame's pose in another: its axes in the other's coordinates, and its origin.
struct Pose {
  Matrix3d rotation = Matrix3d::Identity();
  Vector3d origin = Vector3d::Zero();
};

// An inertia about a frame's origin, in the coordinates of, and about the origin of, the frame
// it sits at `x` in: the first moment moves with the origin, the rotational inertia by the
// parallel-axis theorem, I' = R I Rᵀ − [h×][p×] − [p×][h×] − m [p×]² with h = R h_o, written
// with −[a×][b×] = (a·b) 1 − b aᵀ.
[[gnu::always_inline]] inline Inertia Moved(const Pose& x, const Inertia& inertia) {
  const Vector3d h = x.rotation * inertia.first_moment;
  const Vector3d& p = x.origin;
  const double m = inertia.mass;
  Matrix3d about = x.rotation * inertia.about_origin * x.rotation.transpose();
  about.diagonal().array() += 2 * h.dot(p) + m * p.squaredNorm();
  about -= p * h.transpose() + h * p.transpose() + m * p * p.transpose();
  return {m, h + m * p, about};
}

// A link's mass properties about its own frame's origin.
Inertia LinkInertia(const LinkDescription& link) {
  return Moved({Matrix3d::Identity(), ToVector(link.com_m)},
               {link.mass_kg, Vector3d::Zero(), ToMatrix(link.inertia_kg_m2)});
}

// An articulated-body inertia [[a, b], [bᵀ, c]] (6 × 6, symmetric): motion to force.
struct Articulated {
  Matrix3d a, b, c;
  Articulated() = default;
  explicit Articulated(const Inertia& i)
      : a(i.about_origin), b(CrossMatrix(i.first_moment)), c(i.mass * Matrix3d::Identity()) {}
  Spatial operator*(const Spatial& v) const {
    return {a * v.angular + b * v.linear, b.transpose() * v.angular + c * v.linear};
  }
  Articulated& operator+=(const Articulated& o) {
    a += o.a;
    b += o.b;
    c += o.c;
    return *this;
  }
};

// The body's frame in the world at joint position q, from its parent's (`parent`).
[[gnu::always_inline]] inline Pose BodyPose(const Body& body, const Pose& parent, double q) {
  if (body.prismatic) {
    const Matrix3d rotation = parent.rotation * body.joint_rotation;
    return {rotation,
            parent.origin + parent.rotation * body.joint_origin + rotation * body.axis * q};
  }
  // E R(a, q) = E aaᵀ + cos q E (1 − aaᵀ) + sin q E [a×] (Rodrigues), the three terms kept.
  const Matrix3d local =
      body.turn_fixed + std::cos(q) * body.turn_cos + std::sin(q) * body.turn_sin;
  return {parent.rotation * local, parent.origin + parent.rotation * body.joint_origin};
}

struct FeatherstoneWorkspace final : DynamicsEngine::Workspace {
  explicit FeatherstoneWorkspace(int n)
      : pose(n),
        subspace(n),
        inertia(n),
        velocity(n),
        bias_acceleration(n),
        acceleration(n),
        force(n),
        articulated(n),
        articulated_subspace(n),
        pivot(n),
        joint_force(n),
        at_rest(n, 0.0) {}
  std::vector<Pose> pose;         // each body's frame in the world
  std::vector<Spatial> subspace;  // each joint's motion subspace S (a unit twist), in the world
  std::vector<Inertia> inertia;   // each body's (CRBA: composite) inertia, in the world
  std::vector<Spatial> velocity, bias_acceleration, acceleration, force;
  std::vector<Articulated> articulated;
  std::vector<Spatial> articulated_subspace;  // ABA's U = I^A S
  std::vector<double> pivot, joint_force;     // ABA's D = Sᵀ U and u = τ − Sᵀ p^A
  std::vector<double> at_rest;                // zero joint velocities, for G(q)
};

FeatherstoneWorkspace& Of(DynamicsEngine::Workspace& w) {
  return static_cast<FeatherstoneWorkspace&>(w);
}

}  // namespace

FeatherstoneEngine::FeatherstoneEngine(const RobotDescription& robot)
    : gravity_(ToVector(robot.gravity_m_s2)) {
  robot.Validate();
  // Where each link's frame sits: in which body (−1: the world) and at which pose in its frame.
  struct Place {
    int body;
    Pose pose;
  };
  std::map<std::string, Place> place_of{{robot.root_link, {-1, Pose{}}}};
  Inertia welded_to_world;
  for (const JointDescription& j : robot.joints) {
    const Place parent = place_of.at(j.parent);
    const Pose joint{parent.pose.rotation * ToMatrix(j.origin_rotation),
                     parent.pose.origin + parent.pose.rotation * ToVector(j.origin_xyz_m)};
    const Inertia link = LinkInertia(*robot.FindLink(j.child));
    if (j.is_movable()) {
      Body body;
      body.parent = parent.body;
      body.joint_rotation = joint.rotation;
      body.joint_origin = joint.origin;
      body.axis = ToVector(j.axis).normalized();
      body.prismatic = j.type == JointType::kPrismatic;
      body.inertia = link;
      const Matrix3d along = body.axis * body.axis.transpose();
      body.turn_fixed = joint.rotation * along;
      body.turn_cos = joint.rotation * (Matrix3d::Identity() - along);
      body.turn_sin = joint.rotation * CrossMatrix(body.axis);
      place_of[j.child] = {static_cast<int>(bodies_.size()), Pose{}};
      bodies_.push_back(body);
    } else {
      place_of[j.child] = {parent.body, joint};
      (parent.body < 0 ? welded_to_world : bodies_[parent.body].inertia) += Moved(joint, link);
    }
  }
  world_potential_energy_ = -gravity_.dot(welded_to_world.first_moment);
}

std::unique_ptr<DynamicsEngine::Workspace> FeatherstoneEngine::MakeWorkspace() const {
  return std::make_unique<FeatherstoneWorkspace>(num_joints());
}

// Each body's pose, joint axis (as the twist S) and inertia in the world at q.
void FeatherstoneEngine::CalcKinematics(Workspace& workspace, const double* q) const {
  FeatherstoneWorkspace& w = Of(workspace);
  const Pose world;
  for (int i = 0; i < num_joints(); ++i) {
    const Body& body = bodies_[i];
    const Pose& pose = w.pose[i] =
        BodyPose(body, body.parent < 0 ? world : w.pose[body.parent], q[i]);
    const Vector3d axis = pose.rotation * body.axis;
    // A turn about the axis through the body's origin moves the point at the world's origin
    // with ω × (0 − p) = p × ω.
    w.subspace[i] =
        body.prismatic ? Spatial{Vector3d::Zero(), axis} : Spatial{axis, pose.origin.cross(axis)};
    w.inertia[i] = Moved(pose, body.inertia);
  }
}

// Featherstone's Table 7.1, the base accelerating at −g so that gravity needs no force.
void FeatherstoneEngine::CalcAccelerations(Workspace& workspace, const double* q,
                                           const double* qdot, const double* tau,
                                           double* qddot) const {
  const int n = num_joints();
  if (FillNanUnlessFinite({q, qdot, tau}, n, qddot, n)) return;
  FeatherstoneWorkspace& w = Of(workspace);
  CalcKinematics(workspace, q);
  for (int i = 0; i < n; ++i) {  // outward: velocities, velocity-product terms
    const int parent = bodies_[i].parent;
    const Spatial joint_velocity = w.subspace[i] * qdot[i];
    w.velocity[i] = parent < 0 ? joint_velocity : w.velocity[parent] + joint_velocity;
    w.bias_acceleration[i] = CrossMotion(w.velocity[i], joint_velocity);
    w.articulated[i] = Articulated(w.inertia[i]);
    w.force[i] = CrossForce(w.velocity[i], Times(w.inertia[i], w.velocity[i]));
  }
  for (int i = n - 1; i >= 0; --i) {  // inward: articulated inertias and bias forces
    const Spatial u = w.articulated[i] * w.subspace[i];
    w.articulated_subspace[i] = u;
    w.pivot[i] = w.subspace[i].dot(u);
    w.joint_force[i] = tau[i] - w.subspace[i].dot(w.force[i]);
    const int parent = bodies_[i].parent;
    if (parent < 0) continue;
    Articulated& reduced = w.articulated[i];  // I^a = I^A − U Uᵀ / D
    const double inverse_pivot = 1 / w.pivot[i];
    reduced.a.noalias() -= inverse_pivot * u.angular * u.angular.transpose();
    reduced.b.noalias() -= inverse_pivot * u.angular * u.linear.transpose();
    reduced.c.noalias() -= inverse_pivot * u.linear * u.linear.transpose();
    w.articulated[parent] += reduced;
    w.force[parent] +=
        w.force[i] + reduced * w.bias_acceleration[i] + u * (w.joint_force[i] * inverse_pivot);
  }
  const Spatial world_acceleration{Vector3d::Zero(), -gravity_};
  for (int i = 0; i < n; ++i) {  // outward: accelerations
    const int parent = bodies_[i].parent;
    const Spatial a =
        (parent < 0 ? world_acceleration : w.acceleration[parent]) + w.bias_acceleration[i];
    qddot[i] = (w.joint_force[i] - w.articulated_subspace[i].dot(a)) / w.pivot[i];
    w.acceleration[i] = a + w.subspace[i] * qddot[i];
  }
}

// Featherstone's Table 6.2: composite inertias inward, then each column along the path to the
// root (entries of joints on different branches stay zero).
void FeatherstoneEngine::CalcMassMatrix(Workspace& workspace, const double* q, double* m) const {
  const int n = num_joints();
  if (FillNanUnlessFinite({q}, n, m, n * n)) return;
  FeatherstoneWorkspace& w = Of(workspace);
  CalcKinematics(workspace, q);
  for (int i = n - 1; i >= 0; --i) {
    if (bodies_[i].parent >= 0) w.inertia[bodies_[i].parent] += w.inertia[i];
  }
  Eigen::Map<Eigen::MatrixXd> mass(m, n, n);
  mass.setZero();
  for (int i = 0; i < n; ++i) {
    const Spatial f = Times(w.inertia[i], w.subspace[i]);
    for (int j = i; j >= 0; j = bodies_[j].parent) mass(i, j) = mass(j, i) = w.subspace[j].dot(f);
  }
}

// Featherstone's Table 5.1 at q̈ = 0.
void FeatherstoneEngine::CalcBias(Workspace& workspace, const double* q, const double* qdot,
                                  double* bias) const {
  const int n = num_joints();
  if (FillNanUnlessFinite({q, qdot}, n, bias, n)) return;
  FeatherstoneWorkspace& w = Of(workspace);
  CalcKinematics(workspace, q);
  const Spatial world_acceleration{Vector3d::Zero(), -gravity_};
  for (int i = 0; i < n; ++i) {
    const int parent = bodies_[i].parent;
    const Spatial joint_velocity = w.subspace[i] * qdot[i];
    w.velocity[i] = parent < 0 ? joint_velocity : w.velocity[parent] + joint_velocity;
    w.acceleration[i] = (parent < 0 ? world_acceleration : w.acceleration[parent]) +
                        CrossMotion(w.velocity[i], joint_velocity);
    w.force[i] = Times(w.inertia[i], w.acceleration[i]) +
                 CrossForce(w.velocity[i], Times(w.inertia[i], w.velocity[i]));
  }
  for (int i = n - 1; i >= 0; --i) {
    bias[i] = w.subspace[i].dot(w.force[i]);
    if (bodies_[i].parent >= 0) w.force[bodies_[i].parent] += w.force[i];
  }
}

void FeatherstoneEngine::CalcGravity(Workspace& workspace, const double* q, double* g) const {
  CalcBias(workspace, q, Of(workspace).at_rest.data(), g);
}

double FeatherstoneEngine::CalcEnergy(Workspace& workspace, const double* q,
                                      const double* qdot) const {
  const int n = num_joints();
  double energy = 0;
  if (FillNanUnlessFinite({q, qdot}, n, &energy, 1)) return energy;
  FeatherstoneWorkspace& w = Of(workspace);
  CalcKinematics(workspace, q);
  energy = world_potential_energy_;
  for (int i = 0; i < n; ++i) {
    const int parent = bodies_[i].parent;
    const Spatial joint_velocity = w.subspace[i] * qdot[i];
    w.velocity[i] = parent < 0 ? joint_velocity : w.velocity[parent] + joint_velocity;
    energy += 0.5 * w.velocity[i].dot(Times(w.inertia[i], w.velocity[i])) -
              gravity_.dot(w.inertia[i].first_moment);
  }
  return energy;
}

}  // namespace blocksim
