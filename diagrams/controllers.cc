#include "diagrams/controllers.h"

#include <stdexcept>

#include "blocks/control/deadzone_inverse.h"
#include "blocks/control/dsc_control_law.h"
#include "blocks/control/dsc_filter.h"
#include "blocks/control/dsc_step1.h"
#include "blocks/control/dsc_step2.h"
#include "blocks/control/friction_observer.h"
#include "blocks/control/fuzzy_system.h"
#include "blocks/control/projection_adaptation.h"
#include "blocks/control/sliding_surface.h"
#include "blocks/primitives/constant_source.h"
#include "blocks/primitives/multiplexer.h"
#include "framework/diagram_builder.h"

namespace blocksim {

const std::vector<Variant>& AllVariants() {
  static const std::vector<Variant> all{Variant::kAfDsc, Variant::kAfDsmc, Variant::kAfDsmcD,
                                        Variant::kAfDsmcDf, Variant::kAfDscDf};
  return all;
}

std::string VariantName(Variant variant) {
  switch (variant) {
    case Variant::kAfDsc: return "AF_DSC";
    case Variant::kAfDsmc: return "AF_DSMC";
    case Variant::kAfDsmcD: return "AF_DSMC_D";
    case Variant::kAfDsmcDf: return "AF_DSMC_DF";
    case Variant::kAfDscDf: return "AF_DSC_DF";
  }
  throw std::logic_error("unknown variant");
}

Variant ParseVariant(const std::string& name) {
  std::string valid;
  for (Variant v : AllVariants()) {
    if (VariantName(v) == name) return v;
    valid += (valid.empty() ? "" : ", ") + VariantName(v);
  }
  throw std::invalid_argument("unknown variant '" + name + "' (valid: " + valid + ")");
}

const std::vector<std::string>& EstimateOutputNames() {
  static const std::vector<std::string> names{"rho2",  "rho3",    "sigma0", "sigma1",
                                              "sigma2", "theta",  "B_right", "B_left",
                                              "m_right", "m_left", "W2"};
  return names;
}

namespace {

// Which blocks a variant wires in.
struct Features {
  bool sliding_surface;
  bool deadzone_inverse;
  bool friction_observer;
};

Vector Repeat(double value, int n) { return Vector::Constant(n, value); }

ProjectionAdaptationParams Law(const Vector& gain, const Vector& lower, const Vector& upper,
                               const Vector& initial, double period_s, int signal_size) {
  return {gain, lower, upper, initial, period_s, signal_size};
}

std::unique_ptr<Diagram> MakeVariant(const std::string& name, const ControllerParams& params,
                                     Features features) {
  params.Validate();
  const double ts = params.period_s;
  const TwoLinkModel nominal(params.nominal.arm);
  const ScorbotParams& table1 = params.nominal;
  DiagramBuilder b(name);

  // Step 1 (4.4) and the ξ2 filter.
  auto& step1 = b.AddSystem<DscStep1>(params.c1, "step1");
  auto& xi2 = b.AddSystem<DscFilter>(Vector(params.tau2), ts, "xi2_filter");
  b.Connect(step1.get_output_port("alpha1"), xi2.get_input_port("u"));

  // Step 2 (4.5) with the fuzzy approximators f̂2 (4.3) and the robust bound ρ̂2.
  auto& step2 = b.AddSystem<DscStep2>(params.c2, params.kappa2, nominal, "step2");
  auto& s1_parts = b.AddSystem<Demultiplexer>(std::vector<int>{1, 1}, "S1_parts");
  auto& s1_dot_parts = b.AddSystem<Demultiplexer>(std::vector<int>{1, 1}, "S1_dot_parts");
  auto& s_parts = b.AddSystem<Demultiplexer>(std::vector<int>{1, 1}, "s_parts");
  auto& f2 = b.AddSystem<Multiplexer>(std::vector<int>{1, 1}, "f2");
  auto& w2 = b.AddSystem<Multiplexer>(std::vector<int>{49, 49}, "W2");
  b.Connect(step1.get_output_port("S1"), s1_parts.get_input_port("u"));
  b.Connect(step1.get_output_port("S1_dot"), s1_dot_parts.get_input_port("u"));
  for (int j = 0; j < 2; ++j) {
    const std::string joint = std::to_string(j + 1);
    auto& x = b.AddSystem<Multiplexer>(std::vector<int>{1, 1}, "fuzzy_input_" + joint);
    auto& fls = b.AddSystem<FuzzySystem>(Repeat(params.fuzzy_spacing[j], 2), "fuzzy_" + joint);
    const double w0 = params.w2_initial[j];
    auto& weights = b.AddSystem<ProjectionAdaptation>(
        Law(Repeat(params.eta_w2[j], 49), Repeat(w0 - params.w2_box, 49),
            Repeat(w0 + params.w2_box, 49), Repeat(w0, 49), ts, 1),
        "W2_" + joint);
    const std::string y = "y" + std::to_string(j);
    b.Connect(s1_parts.get_output_port(y), x.get_input_port("u0"));
    b.Connect(s1_dot_parts.get_output_port(y), x.get_input_port("u1"));
    b.Connect(x.get_output_port("y"), fls.get_input_port("x"));
    b.Connect(weights.get_output_port("estimate"), fls.get_input_port("weights"));
    b.Connect(fls.get_output_port("basis"), weights.get_input_port("regressor"));  // Ẇ2 = η s X
    b.Connect(s_parts.get_output_port(y), weights.get_input_port("signal"));
    b.Connect(fls.get_output_port("f"), f2.get_input_port("u" + std::to_string(j)));
    b.Connect(weights.get_output_port("estimate"), w2.get_input_port("u" + std::to_string(j)));
  }
  auto& rho2 = b.AddSystem<ProjectionAdaptation>(
      Law(Vector(params.eta_rho2), Vector::Zero(2), Repeat(params.rho2_max, 2),
          Vector(params.rho2_initial), ts, 0),
      "rho2");
  b.Connect(step2.get_output_port("rho2_regressor"), rho2.get_input_port("regressor"));
  b.Connect(step1.get_output_port("S1"), step2.get_input_port("S1"));
  b.Connect(xi2.get_output_port("xi"), step2.get_input_port("xi2"));
  b.Connect(xi2.get_output_port("xi_dot"), step2.get_input_port("xi2_dot"));
  b.Connect(f2.get_output_port("y"), step2.get_input_port("f2"));
  b.Connect(rho2.get_output_port("estimate"), step2.get_input_port("rho2"));

  // The sliding surface (4.7) gives the adaptation signals s and φ = g_nᵀ s.
  const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
  auto& surface = b.AddSystem<SlidingSurface>(features.sliding_surface ? params.gamma1 : zero,
                                              features.sliding_surface ? params.gamma2 : zero,
                                              table1.motor, nominal, "sliding_surface");
  b.Connect(surface.get_output_port("s"), s_parts.get_input_port("u"));
  const OutputPort& phi = surface.get_output_port("phi");

  // Friction observer (4.2) and its σ̂, θ̂ laws — or no friction estimate at all.
  const FrictionParams& f = table1.friction;
  const OutputPort* friction_hat;
  const OutputPort *sigma0_out, *sigma1_out, *sigma2_out, *theta_out;
  if (features.friction_observer) {
    auto& observer = b.AddSystem<FrictionObserver>(f, ts, "friction_observer");
    auto& sigma0 = b.AddSystem<ProjectionAdaptation>(
        Law(Repeat(-params.eta_sigma0, 2), 0.5 * f.sigma0, 2.0 * f.sigma0, f.sigma0, ts, 2), "sigma0");
    auto& sigma1 = b.AddSystem<ProjectionAdaptation>(
        Law(Repeat(-params.eta_sigma1, 2), 0.5 * f.sigma1, 2.0 * f.sigma1, f.sigma1, ts, 2), "sigma1");
    auto& sigma2 = b.AddSystem<ProjectionAdaptation>(
        Law(Repeat(-params.eta_sigma2, 2), 0.5 * f.sigma2, 2.0 * f.sigma2, f.sigma2, ts, 2), "sigma2");
    auto& theta = b.AddSystem<ProjectionAdaptation>(
        Law(Repeat(params.eta_theta, 2), 0.5 * f.theta, (2.0 * f.theta).cwiseMin(1.0), f.theta, ts, 2),
        "theta");
    b.Connect(observer.get_output_port("z_hat"), sigma0.get_input_port("regressor"));
    b.Connect(observer.get_output_port("zdot_hat"), sigma1.get_input_port("regressor"));
    b.ExportInput(sigma2.get_input_port("regressor"), "qdot");
    b.Connect(observer.get_output_port("theta_regressor"), theta.get_input_port("regressor"));
    for (auto* law : {&sigma0, &sigma1, &sigma2, &theta}) b.Connect(phi, law->get_input_port("signal"));
    b.ExportInput(observer.get_input_port("qdot"), "qdot");
    b.Connect(sigma0.get_output_port("estimate"), observer.get_input_port("sigma0"));
    b.Connect(sigma1.get_output_port("estimate"), observer.get_input_port("sigma1"));
    b.Connect(sigma2.get_output_port("estimate"), observer.get_input_port("sigma2"));
    b.Connect(theta.get_output_port("estimate"), observer.get_input_port("theta"));
    friction_hat = &observer.get_output_port("friction");
    sigma0_out = &sigma0.get_output_port("estimate");
    sigma1_out = &sigma1.get_output_port("estimate");
    sigma2_out = &sigma2.get_output_port("estimate");
    theta_out = &theta.get_output_port("estimate");
  } else {
    friction_hat = &b.AddSystem<ConstantSource>(Vector::Zero(2), "no_friction_estimate").get_output_port("y");
    sigma0_out = &b.AddSystem<ConstantSource>(f.sigma0, "sigma0").get_output_port("y");
    sigma1_out = &b.AddSystem<ConstantSource>(f.sigma1, "sigma1").get_output_port("y");
    sigma2_out = &b.AddSystem<ConstantSource>(f.sigma2, "sigma2").get_output_port("y");
    theta_out = &b.AddSystem<ConstantSource>(f.theta, "theta").get_output_port("y");
  }
  b.Connect(*friction_hat, step2.get_input_port("friction"));

  // Deadzone inverse (4.6) and its m̂, B̂ laws — or α2 straight to the ξ3 filter.
  const DeadzoneParams& dz = table1.deadzone;
  const Vector b_right0 = dz.slope_right.cwiseProduct(dz.break_right);
  const Vector b_left0 = dz.slope_left.cwiseProduct(dz.break_left);
  const OutputPort* alpha2_c;
  const OutputPort *b_right_out, *b_left_out, *m_right_out, *m_left_out;
  if (features.deadzone_inverse) {
    auto& inverse = b.AddSystem<DeadzoneInverse>(nominal, "deadzone_inverse");
    auto& b_right = b.AddSystem<ProjectionAdaptation>(
        Law(Repeat(-params.eta_b, 2), Vector::Zero(2), Repeat(0.5, 2), b_right0, ts, 2), "B_right");
    auto& b_left = b.AddSystem<ProjectionAdaptation>(
        Law(Repeat(-params.eta_b, 2), Repeat(-0.5, 2), Vector::Zero(2), b_left0, ts, 2), "B_left");
    auto& m_right = b.AddSystem<ProjectionAdaptation>(
        Law(Repeat(params.eta_m, 2), Repeat(0.8, 2), Repeat(1.2, 2), dz.slope_right, ts, 2), "m_right");
    auto& m_left = b.AddSystem<ProjectionAdaptation>(
        Law(Repeat(params.eta_m, 2), Repeat(0.8, 2), Repeat(1.2, 2), dz.slope_left, ts, 2), "m_left");
    b.Connect(step2.get_output_port("alpha2"), inverse.get_input_port("alpha2"));
    b.Connect(b_right.get_output_port("estimate"), inverse.get_input_port("B_right"));
    b.Connect(b_left.get_output_port("estimate"), inverse.get_input_port("B_left"));
    b.Connect(m_right.get_output_port("estimate"), inverse.get_input_port("m_right"));
    b.Connect(m_left.get_output_port("estimate"), inverse.get_input_port("m_left"));
    b.Connect(inverse.get_output_port("right"), b_right.get_input_port("regressor"));
    b.Connect(inverse.get_output_port("left"), b_left.get_input_port("regressor"));
    b.Connect(inverse.get_output_port("u_c_right"), m_right.get_input_port("regressor"));
    b.Connect(inverse.get_output_port("u_c_left"), m_left.get_input_port("regressor"));
    for (auto* law : {&b_right, &b_left, &m_right, &m_left}) b.Connect(phi, law->get_input_port("signal"));
    b.ExportInput(inverse.get_input_port("q"), "q");
    alpha2_c = &inverse.get_output_port("alpha2_c");
    b_right_out = &b_right.get_output_port("estimate");
    b_left_out = &b_left.get_output_port("estimate");
    m_right_out = &m_right.get_output_port("estimate");
    m_left_out = &m_left.get_output_port("estimate");
  } else {
    alpha2_c = &step2.get_output_port("alpha2");
    b_right_out = &b.AddSystem<ConstantSource>(b_right0, "B_right").get_output_port("y");
    b_left_out = &b.AddSystem<ConstantSource>(b_left0, "B_left").get_output_port("y");
    m_right_out = &b.AddSystem<ConstantSource>(dz.slope_right, "m_right").get_output_port("y");
    m_left_out = &b.AddSystem<ConstantSource>(dz.slope_left, "m_left").get_output_port("y");
  }

  // The ξ3 filter, the surface, ρ̂3 and the final control law (4.8).
  auto& xi3 = b.AddSystem<DscFilter>(Vector(params.tau3), ts, "xi3_filter");
  b.Connect(*alpha2_c, xi3.get_input_port("u"));
  b.Connect(xi3.get_output_port("xi"), surface.get_input_port("xi3"));
  b.Connect(step1.get_output_port("S1"), surface.get_input_port("S1"));
  b.Connect(step2.get_output_port("S2"), surface.get_input_port("S2"));
  auto& rho3 = b.AddSystem<ProjectionAdaptation>(
      Law(Vector(params.eta_rho3), Repeat(-params.rho3_bound, 2), Repeat(params.rho3_bound, 2),
          Vector::Zero(2), ts, 0),
      "rho3");
  b.Connect(surface.get_output_port("chi"), rho3.get_input_port("regressor"));
  DscControlLawParams law_params{params.c2, features.sliding_surface ? params.gamma1 : zero,
                                 features.sliding_surface ? params.gamma2 : zero, params.k1,
                                 features.sliding_surface ? params.k2 : zero};
  auto& law = b.AddSystem<DscControlLaw>(law_params, table1.motor, nominal, "control_law");
  b.Connect(step1.get_output_port("S1"), law.get_input_port("S1"));
  b.Connect(step1.get_output_port("S1_dot"), law.get_input_port("S1_dot"));
  b.Connect(step2.get_output_port("S2"), law.get_input_port("S2"));
  b.Connect(step2.get_output_port("rob2"), law.get_input_port("rob2"));
  b.Connect(surface.get_output_port("S3"), law.get_input_port("S3"));
  b.Connect(surface.get_output_port("chi"), law.get_input_port("chi"));
  b.Connect(xi3.get_output_port("xi"), law.get_input_port("xi3"));
  b.Connect(xi3.get_output_port("xi_dot"), law.get_input_port("xi3_dot"));
  b.Connect(*alpha2_c, law.get_input_port("alpha2_c"));
  b.Connect(rho3.get_output_port("estimate"), law.get_input_port("rho3"));

  // The measured and reference signals, driven from the diagram's inputs.
  b.ExportInput(step1.get_input_port("qd"), "qd");
  b.ExportInput(step1.get_input_port("qd_dot"), "qd_dot");
  for (const InputPort* in : {&step1.get_input_port("q"), &step2.get_input_port("q"),
                              &surface.get_input_port("q"), &law.get_input_port("q")}) {
    b.ExportInput(*in, "q");
  }
  for (const InputPort* in : {&step1.get_input_port("qdot"), &step2.get_input_port("qdot"),
                              &law.get_input_port("qdot")}) {
    b.ExportInput(*in, "qdot");
  }
  b.ExportInput(surface.get_input_port("i"), "i");
  b.ExportInput(law.get_input_port("i"), "i");

  b.ExportOutput(law.get_output_port("V"), "V");
  b.ExportOutput(surface.get_output_port("chi"), "chi");
  b.ExportOutput(*friction_hat, "friction_hat");
  b.ExportOutput(rho2.get_output_port("estimate"), "rho2");
  b.ExportOutput(rho3.get_output_port("estimate"), "rho3");
  b.ExportOutput(*sigma0_out, "sigma0");
  b.ExportOutput(*sigma1_out, "sigma1");
  b.ExportOutput(*sigma2_out, "sigma2");
  b.ExportOutput(*theta_out, "theta");
  b.ExportOutput(*b_right_out, "B_right");
  b.ExportOutput(*b_left_out, "B_left");
  b.ExportOutput(*m_right_out, "m_right");
  b.ExportOutput(*m_left_out, "m_left");
  b.ExportOutput(w2.get_output_port("y"), "W2");
  return b.Build();
}

}  // namespace

std::unique_ptr<Diagram> MakeAfDsc(const ControllerParams& params) {
  return MakeVariant("AF_DSC", params, {false, false, false});
}
std::unique_ptr<Diagram> MakeAfDsmc(const ControllerParams& params) {
  return MakeVariant("AF_DSMC", params, {true, false, false});
}
std::unique_ptr<Diagram> MakeAfDsmcD(const ControllerParams& params) {
  return MakeVariant("AF_DSMC_D", params, {true, true, false});
}
std::unique_ptr<Diagram> MakeAfDsmcDf(const ControllerParams& params) {
  return MakeVariant("AF_DSMC_DF", params, {true, true, true});
}
std::unique_ptr<Diagram> MakeAfDscDf(const ControllerParams& params) {
  return MakeVariant("AF_DSC_DF", params, {false, true, true});
}

std::unique_ptr<Diagram> MakeController(Variant variant, const ControllerParams& params) {
  switch (variant) {
    case Variant::kAfDsc: return MakeAfDsc(params);
    case Variant::kAfDsmc: return MakeAfDsmc(params);
    case Variant::kAfDsmcD: return MakeAfDsmcD(params);
    case Variant::kAfDsmcDf: return MakeAfDsmcDf(params);
    case Variant::kAfDscDf: return MakeAfDscDf(params);
  }
  throw std::logic_error("unknown variant");
}

}  // namespace blocksim
