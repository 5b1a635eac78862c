#include "diagrams/controllers.h"

#include <map>
#include <stdexcept>

#include "blocks/control/deadzone_inverse.h"
#include "blocks/control/dsc_control_law.h"
#include "blocks/control/dsc_filter.h"
#include "blocks/control/dsc_step1.h"
#include "blocks/control/dsc_step2.h"
#include "blocks/control/friction_observer.h"
#include "blocks/control/fuzzy_system.h"
#include "blocks/control/nominal_mass_matrix.h"
#include "blocks/control/projection_adaptation.h"
#include "blocks/control/sliding_surface.h"
#include "blocks/primitives/constant_source.h"
#include "blocks/primitives/multiplexer.h"
#include "framework/diagram_builder.h"

namespace blocksim {

const std::vector<VariantInfo>& VariantTable() {
  //                                              sliding  deadzone  friction
  static const std::vector<VariantInfo> table{
      {Variant::kAfDsc, "AF_DSC", {false, false, false}},
      {Variant::kAfDsmc, "AF_DSMC", {true, false, false}},
      {Variant::kAfDsmcD, "AF_DSMC_D", {true, true, false}},
      {Variant::kAfDsmcDf, "AF_DSMC_DF", {true, true, true}},
      {Variant::kAfDscDf, "AF_DSC_DF", {false, true, true}},
  };
  return table;
}

const NameTable<Variant>& VariantNames() {
  static const NameTable<Variant> names = [] {
    NameTable<Variant> n;
    for (const VariantInfo& v : VariantTable()) n.emplace_back(v.variant, v.name);
    return n;
  }();
  return names;
}

const std::vector<Variant>& AllVariants() {
  static const std::vector<Variant> all = [] {
    std::vector<Variant> v;
    for (const VariantInfo& info : VariantTable()) v.push_back(info.variant);
    return v;
  }();
  return all;
}

std::string VariantName(Variant variant) { return NameOf(VariantNames(), variant); }

Variant ParseVariant(const std::string& name) { return ParseName(VariantNames(), name, "variant"); }

const std::vector<std::string>& ControllerInputNames() {
  static const std::vector<std::string> names{"qd", "qd_dot", "q", "qdot", "i"};
  return names;
}

const std::vector<EstimateOutput>& EstimateOutputs() {
  static const std::vector<EstimateOutput> outputs{
      {"rho2", &EstimateLaws::rho2, AdaptedBy::kEveryVariant},
      {"rho3", &EstimateLaws::rho3, AdaptedBy::kEveryVariant},
      {"sigma0", &EstimateLaws::sigma0, AdaptedBy::kFrictionObserver},
      {"sigma1", &EstimateLaws::sigma1, AdaptedBy::kFrictionObserver},
      {"sigma2", &EstimateLaws::sigma2, AdaptedBy::kFrictionObserver},
      {"theta", &EstimateLaws::theta, AdaptedBy::kFrictionObserver},
      {"B_right", &EstimateLaws::b_right, AdaptedBy::kDeadzoneInverse},
      {"B_left", &EstimateLaws::b_left, AdaptedBy::kDeadzoneInverse},
      {"m_right", &EstimateLaws::m_right, AdaptedBy::kDeadzoneInverse},
      {"m_left", &EstimateLaws::m_left, AdaptedBy::kDeadzoneInverse},
  };
  return outputs;
}

const std::vector<std::string>& EstimateOutputNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const EstimateOutput& e : EstimateOutputs()) n.push_back(e.port);
    n.push_back("W2");
    return n;
  }();
  return names;
}

namespace {

const EstimateOutput& EstimateByPort(const std::string& port) {
  for (const EstimateOutput& e : EstimateOutputs())
    if (port == e.port) return e;
  throw std::logic_error("no estimate output '" + port + "'");
}

// One controller diagram being wired: one method per feature of CONTROL.md 4, each adding its
// blocks and keeping the output ports the later features read.
class ControllerWiring {
 public:
  ControllerWiring(const std::string& name, const ControllerParams& params,
                   VariantFeatures features)
      : b_(name), p_(params), f_(features), n_(params.num_joints()) {}

  std::unique_ptr<Diagram> Wire() {
    AddNominalModel();
    AddStep1();
    AddStep2();
    AddSlidingSurface();
    AddFrictionEstimate();
    AddDeadzoneInverse();
    AddControlLaw();
    ExportSignals();
    return b_.Build();
  }

 private:
  // A law of CONTROL.md 4.9 as a block; signal_size as ProjectionAdaptationParams'.
  ProjectionAdaptation& AddLaw(const EstimateLaw& law, int signal_size, const std::string& name) {
    return b_.AddSystem<ProjectionAdaptation>(
        ProjectionAdaptationParams{law.gain, law.lower, law.upper, law.initial, p_.period_s,
                                   signal_size},
        name);
  }
  // The law of estimate `port`, its estimate exported as `port`.
  ProjectionAdaptation& AddEstimate(const std::string& port, int signal_size) {
    auto& law = AddLaw(p_.laws.*EstimateByPort(port).law, signal_size, port);
    estimates_[port] = &law.get_output_port("estimate");
    return law;
  }
  // The estimates of a feature the variant does not wire in: constant at their initial values.
  void ConstantEstimates(AdaptedBy feature) {
    for (const EstimateOutput& e : EstimateOutputs()) {
      if (e.adapted_by != feature) continue;
      estimates_[e.port] =
          &b_.AddSystem<ConstantSource>((p_.laws.*e.law).initial, e.port).get_output_port("y");
    }
  }
  // An input of the diagram; exported in ControllerInputNames' order by ExportSignals.
  void Input(const InputPort& port, const std::string& name) { inputs_[name].push_back(&port); }
  Vector Gains(const Vector& v) const { return f_.sliding_surface ? v : Vector::Zero(n_); }

  // M_n(q) and g_n = M_n(q)⁻¹ (4.1), once per sample for every block that needs them.
  void AddNominalModel() {
    auto& nominal = b_.AddSystem<NominalMassMatrix>(p_.model, "nominal_model");
    Input(nominal.get_input_port("q"), "q");
    m_n_ = &nominal.get_output_port("M_n");
    g_n_ = &nominal.get_output_port("g_n");
  }

  // Step 1 (4.4) and the ξ2 filter.
  void AddStep1() {
    step1_ = &b_.AddSystem<DscStep1>(p_.c1, "step1");
    xi2_ = &b_.AddSystem<DscFilter>(p_.tau2, p_.period_s, "xi2_filter");
    b_.Connect(step1_->get_output_port("alpha1"), xi2_->get_input_port("u"));
  }

  // Step 2 (4.5) with one fuzzy approximator f̂2_j per joint (4.3), its W2_j law, and ρ̂2.
  void AddStep2() {
    step2_ = &b_.AddSystem<DscStep2>(p_.c2, p_.kappa2, "step2");
    b_.Connect(*g_n_, step2_->get_input_port("g_n"));
    const std::vector<int> ones(n_, 1);
    auto& s1_parts = b_.AddSystem<Demultiplexer>(ones, "S1_parts");
    auto& s1_dot_parts = b_.AddSystem<Demultiplexer>(ones, "S1_dot_parts");
    s_parts_ = &b_.AddSystem<Demultiplexer>(ones, "s_parts");
    auto& f2 = b_.AddSystem<Multiplexer>(ones, "f2");
    b_.Connect(step1_->get_output_port("S1"), s1_parts.get_input_port("u"));
    b_.Connect(step1_->get_output_port("S1_dot"), s1_dot_parts.get_input_port("u"));
    std::vector<ProjectionAdaptation*> weights;
    for (int j = 0; j < n_; ++j) {
      const std::string joint = std::to_string(j + 1), y = "y" + std::to_string(j),
                        u = "u" + std::to_string(j);
      auto& x = b_.AddSystem<Multiplexer>(std::vector<int>{1, 1}, "fuzzy_input_" + joint);
      auto& fls =
          b_.AddSystem<FuzzySystem>(Vector::Constant(2, p_.fuzzy_spacing[j]), "fuzzy_" + joint);
      const int rules = fls.num_rules();
      const double w0 = p_.w2_initial[j];
      const EstimateLaw law{Vector::Constant(rules, p_.eta_w2[j]),
                            Vector::Constant(rules, w0 - p_.w2_box),
                            Vector::Constant(rules, w0 + p_.w2_box), Vector::Constant(rules, w0)};
      auto& w = AddLaw(law, 1, "W2_" + joint);
      b_.Connect(s1_parts.get_output_port(y), x.get_input_port("u0"));
      b_.Connect(s1_dot_parts.get_output_port(y), x.get_input_port("u1"));
      b_.Connect(x.get_output_port("y"), fls.get_input_port("x"));
      b_.Connect(w.get_output_port("estimate"), fls.get_input_port("weights"));
      b_.Connect(fls.get_output_port("basis"), w.get_input_port("regressor"));  // Ẇ2 = η s X
      b_.Connect(s_parts_->get_output_port(y), w.get_input_port("signal"));
      b_.Connect(fls.get_output_port("f"), f2.get_input_port(u));
      weights.push_back(&w);
    }
    std::vector<int> sizes;
    for (const ProjectionAdaptation* w : weights)
      sizes.push_back(w->get_output_port("estimate").size());
    auto& w2 = b_.AddSystem<Multiplexer>(sizes, "W2");
    for (int j = 0; j < n_; ++j) {
      b_.Connect(weights[j]->get_output_port("estimate"),
                 w2.get_input_port("u" + std::to_string(j)));
    }
    w2_out_ = &w2.get_output_port("y");
    auto& rho2 = AddEstimate("rho2", 0);
    b_.Connect(step2_->get_output_port("rho2_regressor"), rho2.get_input_port("regressor"));
    b_.Connect(step1_->get_output_port("S1"), step2_->get_input_port("S1"));
    b_.Connect(xi2_->get_output_port("xi"), step2_->get_input_port("xi2"));
    b_.Connect(xi2_->get_output_port("xi_dot"), step2_->get_input_port("xi2_dot"));
    b_.Connect(f2.get_output_port("y"), step2_->get_input_port("f2"));
    b_.Connect(rho2.get_output_port("estimate"), step2_->get_input_port("rho2"));
  }

  // The sliding surface (4.7) gives the adaptation signals s and φ = g_nᵀ s.
  void AddSlidingSurface() {
    surface_ = &b_.AddSystem<SlidingSurface>(Gains(p_.gamma1), Gains(p_.gamma2), p_.motor,
                                             "sliding_surface");
    b_.Connect(*g_n_, surface_->get_input_port("g_n"));
    b_.Connect(surface_->get_output_port("s"), s_parts_->get_input_port("u"));
  }

  // Friction observer (4.2) with its σ̂, θ̂ laws, or no friction estimate (and constant σ̂, θ̂).
  void AddFrictionEstimate() {
    if (!f_.friction_observer) {
      friction_hat_ = &b_.AddSystem<ConstantSource>(Vector::Zero(n_), "no_friction_estimate")
                           .get_output_port("y");
      ConstantEstimates(AdaptedBy::kFrictionObserver);
    } else {
      auto& observer =
          b_.AddSystem<FrictionObserver>(p_.friction, p_.period_s, "friction_observer");
      auto& sigma0 = AddEstimate("sigma0", n_);
      auto& sigma1 = AddEstimate("sigma1", n_);
      auto& sigma2 = AddEstimate("sigma2", n_);
      auto& theta = AddEstimate("theta", n_);
      b_.Connect(observer.get_output_port("z_hat"), sigma0.get_input_port("regressor"));
      b_.Connect(observer.get_output_port("zdot_hat"), sigma1.get_input_port("regressor"));
      Input(sigma2.get_input_port("regressor"), "qdot");
      b_.Connect(observer.get_output_port("theta_regressor"), theta.get_input_port("regressor"));
      for (auto* law : {&sigma0, &sigma1, &sigma2, &theta}) {
        b_.Connect(surface_->get_output_port("phi"), law->get_input_port("signal"));
      }
      Input(observer.get_input_port("qdot"), "qdot");
      b_.Connect(sigma0.get_output_port("estimate"), observer.get_input_port("sigma0"));
      b_.Connect(sigma1.get_output_port("estimate"), observer.get_input_port("sigma1"));
      b_.Connect(sigma2.get_output_port("estimate"), observer.get_input_port("sigma2"));
      b_.Connect(theta.get_output_port("estimate"), observer.get_input_port("theta"));
      friction_hat_ = &observer.get_output_port("friction");
    }
    b_.Connect(*friction_hat_, step2_->get_input_port("friction"));
  }

  // Deadzone inverse (4.6) with its m̂, B̂ laws, or α2 straight to the ξ3 filter.
  void AddDeadzoneInverse() {
    if (!f_.deadzone_inverse) {
      alpha2_c_ = &step2_->get_output_port("alpha2");
      ConstantEstimates(AdaptedBy::kDeadzoneInverse);
      return;
    }
    auto& inverse = b_.AddSystem<DeadzoneInverse>(n_, "deadzone_inverse");
    b_.Connect(*m_n_, inverse.get_input_port("M_n"));
    b_.Connect(*g_n_, inverse.get_input_port("g_n"));
    auto& b_right = AddEstimate("B_right", n_);
    auto& b_left = AddEstimate("B_left", n_);
    auto& m_right = AddEstimate("m_right", n_);
    auto& m_left = AddEstimate("m_left", n_);
    b_.Connect(step2_->get_output_port("alpha2"), inverse.get_input_port("alpha2"));
    b_.Connect(b_right.get_output_port("estimate"), inverse.get_input_port("B_right"));
    b_.Connect(b_left.get_output_port("estimate"), inverse.get_input_port("B_left"));
    b_.Connect(m_right.get_output_port("estimate"), inverse.get_input_port("m_right"));
    b_.Connect(m_left.get_output_port("estimate"), inverse.get_input_port("m_left"));
    b_.Connect(inverse.get_output_port("right"), b_right.get_input_port("regressor"));
    b_.Connect(inverse.get_output_port("left"), b_left.get_input_port("regressor"));
    b_.Connect(inverse.get_output_port("u_c_right"), m_right.get_input_port("regressor"));
    b_.Connect(inverse.get_output_port("u_c_left"), m_left.get_input_port("regressor"));
    for (auto* law : {&b_right, &b_left, &m_right, &m_left}) {
      b_.Connect(surface_->get_output_port("phi"), law->get_input_port("signal"));
    }
    alpha2_c_ = &inverse.get_output_port("alpha2_c");
  }

  // The ξ3 filter, the surface's inputs, ρ̂3 and the final control law (4.8).
  void AddControlLaw() {
    auto& xi3 = b_.AddSystem<DscFilter>(p_.tau3, p_.period_s, "xi3_filter");
    b_.Connect(*alpha2_c_, xi3.get_input_port("u"));
    b_.Connect(xi3.get_output_port("xi"), surface_->get_input_port("xi3"));
    b_.Connect(step1_->get_output_port("S1"), surface_->get_input_port("S1"));
    b_.Connect(step2_->get_output_port("S2"), surface_->get_input_port("S2"));
    auto& rho3 = AddEstimate("rho3", 0);
    b_.Connect(surface_->get_output_port("chi"), rho3.get_input_port("regressor"));
    const DscControlLawParams law_params{p_.c2, Gains(p_.gamma1), Gains(p_.gamma2), p_.k1,
                                         Gains(p_.k2)};
    law_ = &b_.AddSystem<DscControlLaw>(law_params, p_.motor, "control_law");
    b_.Connect(*m_n_, law_->get_input_port("M_n"));
    b_.Connect(*g_n_, law_->get_input_port("g_n"));
    b_.Connect(step1_->get_output_port("S1"), law_->get_input_port("S1"));
    b_.Connect(step1_->get_output_port("S1_dot"), law_->get_input_port("S1_dot"));
    b_.Connect(step2_->get_output_port("S2"), law_->get_input_port("S2"));
    b_.Connect(step2_->get_output_port("rob2"), law_->get_input_port("rob2"));
    b_.Connect(surface_->get_output_port("S3"), law_->get_input_port("S3"));
    b_.Connect(surface_->get_output_port("chi"), law_->get_input_port("chi"));
    b_.Connect(xi3.get_output_port("xi"), law_->get_input_port("xi3"));
    b_.Connect(xi3.get_output_port("xi_dot"), law_->get_input_port("xi3_dot"));
    b_.Connect(*alpha2_c_, law_->get_input_port("alpha2_c"));
    b_.Connect(rho3.get_output_port("estimate"), law_->get_input_port("rho3"));
  }

  // The measured and reference signals in, the voltage and the estimates out, in the order of
  // the header's list.
  void ExportSignals() {
    Input(step1_->get_input_port("qd"), "qd");
    Input(step1_->get_input_port("qd_dot"), "qd_dot");
    Input(step1_->get_input_port("q"), "q");
    for (const InputPort* in : {&step1_->get_input_port("qdot"), &step2_->get_input_port("qdot"),
                                &law_->get_input_port("qdot")}) {
      Input(*in, "qdot");
    }
    Input(surface_->get_input_port("i"), "i");
    Input(law_->get_input_port("i"), "i");
    for (const std::string& name : ControllerInputNames())
      for (const InputPort* port : inputs_.at(name)) b_.ExportInput(*port, name);

    b_.ExportOutput(law_->get_output_port("V"), "V");
    b_.ExportOutput(surface_->get_output_port("chi"), "chi");
    b_.ExportOutput(*friction_hat_, "friction_hat");
    for (const EstimateOutput& e : EstimateOutputs())
      b_.ExportOutput(*estimates_.at(e.port), e.port);
    b_.ExportOutput(*w2_out_, "W2");
  }

  DiagramBuilder b_;
  const ControllerParams& p_;
  VariantFeatures f_;
  int n_;
  DscStep1* step1_ = nullptr;
  DscFilter* xi2_ = nullptr;
  DscStep2* step2_ = nullptr;
  Demultiplexer* s_parts_ = nullptr;
  SlidingSurface* surface_ = nullptr;
  DscControlLaw* law_ = nullptr;
  const OutputPort *m_n_ = nullptr, *g_n_ = nullptr;
  const OutputPort *w2_out_ = nullptr, *friction_hat_ = nullptr, *alpha2_c_ = nullptr;
  std::map<std::string, const OutputPort*> estimates_;           // by port name
  std::map<std::string, std::vector<const InputPort*>> inputs_;  // by diagram input name
};

}  // namespace

std::unique_ptr<Diagram> MakeController(Variant variant, const ControllerParams& params) {
  params.Validate();
  for (const VariantInfo& v : VariantTable())
    if (v.variant == variant) return ControllerWiring(v.name, params, v.features).Wire();
  throw std::logic_error("MakeController: a variant missing from VariantTable");
}

}  // namespace blocksim
