// multibody/: robot descriptions and URDF files, the paper's arm, kinematics, the nominal-dynamics
// interface (implementable in Python) and the two arm blocks.
#include "multibody/analytic_two_link_arm.h"
#include "multibody/arm_model.h"
#include "multibody/engines.h"
#include "multibody/kinematics.h"
#include "multibody/nominal_dynamics.h"
#include "multibody/rigid_body_arm.h"
#include "multibody/robot_description.h"
#include "multibody/two_link_model.h"
#include "multibody/urdf_loader.h"
#include "python/src/bindings.h"
#include "python/src/fields_py.h"

namespace blocksim::python {
namespace {

/// NominalDynamics written in Python: num_joints(), CalcMassMatrix(q) → M, CalcBias(q, qdot) →
/// C(q, q̇)q̇ + G(q), CalcGravity(q) → G(q), each returning its value (checked for size).
class PyNominalDynamics : public NominalDynamics {
 public:
  int num_joints() const override { PYBIND11_OVERRIDE_PURE(int, NominalDynamics, num_joints); }
  void CalcMassMatrix(const ConstVectorView& q, Eigen::Ref<Eigen::MatrixXd> m) const override {
    py::gil_scoped_acquire gil;
    Assign(Call("CalcMassMatrix", Vector(q)).cast<Matrix>(), m, "CalcMassMatrix");
  }
  void CalcBias(const ConstVectorView& q, const ConstVectorView& qdot,
                Eigen::Ref<Eigen::VectorXd> bias) const override {
    py::gil_scoped_acquire gil;
    Assign(Call("CalcBias", Vector(q), Vector(qdot)).cast<Vector>(), bias, "CalcBias");
  }
  void CalcGravity(const ConstVectorView& q, Eigen::Ref<Eigen::VectorXd> g) const override {
    py::gil_scoped_acquire gil;
    Assign(Call("CalcGravity", Vector(q)).cast<Vector>(), g, "CalcGravity");
  }

 private:
  template <class... Args>
  py::object Call(const char* method, Args&&... args) const {
    py::function f = py::get_override(static_cast<const NominalDynamics*>(this), method);
    if (!f)
      throw std::logic_error(std::string("NominalDynamics written in Python: ") + method +
                             " is not implemented");
    return f(std::forward<Args>(args)...);
  }
  template <class Value, class Out>
  static void Assign(const Value& value, Out& out, const char* method) {
    if (value.rows() != out.rows() || value.cols() != out.cols()) {
      throw std::invalid_argument(std::string("NominalDynamics written in Python: ") + method +
                                  " returned " + std::to_string(value.rows()) + "×" +
                                  std::to_string(value.cols()) + ", expected " +
                                  std::to_string(out.rows()) + "×" + std::to_string(out.cols()));
    }
    out = value;
  }
};

void BindRobotDescriptions(py::module_& m) {
  py::class_<LinkDescription>(m, "LinkDescription")
      .def(py::init<>())
      .def_readwrite("name", &LinkDescription::name)
      .def_readwrite("mass_kg", &LinkDescription::mass_kg)
      .def_readwrite("com_m", &LinkDescription::com_m)
      .def_readwrite("inertia_kg_m2", &LinkDescription::inertia_kg_m2, "row-major 3×3, 9 values");
  py::enum_<JointType>(m, "JointType")
      .value("kRevolute", JointType::kRevolute)
      .value("kContinuous", JointType::kContinuous)
      .value("kPrismatic", JointType::kPrismatic)
      .value("kFixed", JointType::kFixed);
  m.def("JointTypeName", &JointTypeName, "type"_a);
  py::class_<JointLimits>(m, "JointLimits")
      .def(py::init<>())
      .def_readwrite("has_position_limits", &JointLimits::has_position_limits)
      .def_readwrite("lower", &JointLimits::lower)
      .def_readwrite("upper", &JointLimits::upper)
      .def_readwrite("effort", &JointLimits::effort)
      .def_readwrite("velocity", &JointLimits::velocity);
  py::class_<JointDescription>(m, "JointDescription")
      .def(py::init<>())
      .def_readwrite("name", &JointDescription::name)
      .def_readwrite("type", &JointDescription::type)
      .def_readwrite("parent", &JointDescription::parent)
      .def_readwrite("child", &JointDescription::child)
      .def_readwrite("origin_xyz_m", &JointDescription::origin_xyz_m)
      .def_readwrite("origin_rotation", &JointDescription::origin_rotation)
      .def_readwrite("axis", &JointDescription::axis)
      .def_readwrite("limits", &JointDescription::limits)
      .def("is_movable", &JointDescription::is_movable);
  py::class_<RobotDescription>(m, "RobotDescription")
      .def(py::init<>())
      .def_readwrite("name", &RobotDescription::name)
      .def_readwrite("source", &RobotDescription::source)
      .def_readwrite("root_link", &RobotDescription::root_link)
      .def_readwrite("links", &RobotDescription::links)
      .def_readwrite("joints", &RobotDescription::joints)
      .def_readwrite("gravity_m_s2", &RobotDescription::gravity_m_s2)
      .def_readonly("warnings", &RobotDescription::warnings,
                    "what the loader accepted by a convention of Drake or Gazebo, one line each")
      .def("num_joints", &RobotDescription::num_joints)
      .def("movable_joint_names",
           [](const RobotDescription& r) {
             std::vector<std::string> names;
             for (const JointDescription* j : r.movable_joints()) names.push_back(j->name);
             return names;
           })
      .def("AddPointMass", &RobotDescription::AddPointMass, "link"_a, "point_m"_a, "mass_kg"_a)
      .def("Validate", &RobotDescription::Validate)
      .def("__repr__", [](const RobotDescription& r) {
        return "<RobotDescription '" + r.name + "': " + std::to_string(r.num_joints()) + " joints>";
      });
  py::class_<UrdfOptions>(m, "UrdfOptions")
      .def(py::init([](const Vec3& gravity) { return UrdfOptions{gravity}; }),
           "gravity_m_s2"_a = Vec3{0, 0, -9.81})
      .def_readwrite("gravity_m_s2", &UrdfOptions::gravity_m_s2);
  m.def("LoadUrdf", &LoadUrdf, "path"_a, "options"_a = UrdfOptions{});
  m.def("ParseUrdf", &ParseUrdf, "xml"_a, "source"_a, "options"_a = UrdfOptions{});
}

void BindArmModels(py::module_& m) {
  BindFields(py::class_<ArmLink>(m, "ArmLink"));
  BindFields(py::class_<ArmModel>(m, "ArmModel"))
      .def_static("ScorbotPaper", &ArmModel::ScorbotPaper)
      .def("num_joints", &ArmModel::num_joints)
      .def("tip_mass_kg", &ArmModel::tip_mass_kg, "joint"_a)
      .def("Validate", &ArmModel::Validate, "who"_a = "ArmModel");
  m.def("PlanarArmDescription", &PlanarArmDescription, "arm"_a);

  py::class_<TwoLinkKinematics>(m, "TwoLinkKinematics")
      .def(py::init<double, double>(), "l1"_a, "l2"_a)
      .def_readonly("l1_m", &TwoLinkKinematics::l1_m)
      .def_readonly("l2_m", &TwoLinkKinematics::l2_m)
      .def("Forward", &TwoLinkKinematics::Forward, "q"_a)
      .def("Inverse", &TwoLinkKinematics::Inverse, "x"_a)
      .def("Jacobian", &TwoLinkKinematics::Jacobian, "q"_a);
}

void BindDynamics(py::module_& m) {
  using View = NominalDynamics::ConstVectorView;
  py::class_<NominalDynamics, PyNominalDynamics>(
      m, "NominalDynamics",
      "M(q), C(q, q̇)q̇ + G(q), G(q). Subclass it in Python by "
      "implementing num_joints, CalcMassMatrix(q), CalcBias(q, qdot), "
      "CalcGravity(q), each returning its value.")
      .def(py::init<>())
      .def("num_joints", &NominalDynamics::num_joints)
      .def(
          "MassMatrix",
          [](const NominalDynamics& d, const Vector& q) { return d.MassMatrix(View(q)); }, "q"_a,
          py::call_guard<py::gil_scoped_release>())
      .def(
          "Bias",
          [](const NominalDynamics& d, const Vector& q, const Vector& qdot) {
            return d.Bias(View(q), View(qdot));
          },
          "q"_a, "qdot"_a, py::call_guard<py::gil_scoped_release>())
      .def(
          "GravityVector",
          [](const NominalDynamics& d, const Vector& q) { return d.GravityVector(View(q)); }, "q"_a,
          py::call_guard<py::gil_scoped_release>());
  py::class_<TwoLinkModel, NominalDynamics>(m, "TwoLinkModel")
      .def(py::init<const ArmModel&>(), "arm"_a)
      .def("Acceleration", &TwoLinkModel::Acceleration, "q"_a, "qdot"_a, "tau"_a)
      .def("CoriolisTimesVelocity", &TwoLinkModel::CoriolisTimesVelocity, "q"_a, "qdot"_a)
      .def("Energy", &TwoLinkModel::Energy, "q"_a, "qdot"_a);
  BindEnum(m, "Engine", EngineNames());
  py::class_<RigidBodyNominalDynamics, NominalDynamics>(m, "RigidBodyNominalDynamics")
      .def(py::init<const RobotDescription&, Engine>(), "robot"_a,
           "engine"_a = Engine::kFeatherstone);

  py::class_<AnalyticTwoLinkArm, LeafSystem>(m, "AnalyticTwoLinkArm")
      .def(py::init<const ArmModel&, std::string>(), "arm"_a, "name"_a = "arm")
      .def("model", &AnalyticTwoLinkArm::model, py::return_value_policy::reference_internal);
  py::class_<RigidBodyArm, LeafSystem>(m, "RigidBodyArm")
      .def(py::init<const RobotDescription&, Engine, std::string>(), "robot"_a,
           "engine"_a = Engine::kFeatherstone, "name"_a = "arm")
      .def(py::init<const ArmModel&, Engine, std::string>(), "arm"_a, "engine"_a, "name"_a = "arm")
      .def("num_joints", &RigidBodyArm::num_joints)
      .def("engine", &RigidBodyArm::engine_kind)
      .def("robot", &RigidBodyArm::robot, py::return_value_policy::copy);
}

}  // namespace

void BindMultibody(py::module_& m) {
  BindRobotDescriptions(m);
  BindArmModels(m);
  BindDynamics(m);
}

}  // namespace blocksim::python
