#include "framework/analysis/linearize.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

#include "framework/analysis/differences.h"
#include "framework/analysis/periodic_start.h"
#include "framework/format.h"
#include "framework/leaf_system.h"
#include "framework/program.h"

namespace blocksim {

using internal::CentralDifferences;
using internal::CheckFinitePoint;
using internal::Judge;
using internal::PeriodicStart;

namespace {

std::vector<int> PortIndices(const std::vector<std::string>& names, int count,
                             const std::function<int(const std::string&)>& index_of) {
  std::vector<int> indices;
  if (names.empty()) {
    for (int i = 0; i < count; ++i) indices.push_back(i);
  }
  for (const std::string& n : names) indices.push_back(index_of(n));
  return indices;
}

template <class Port>
std::vector<std::string> EntryNames(const std::vector<const Port*>& ports) {
  std::vector<std::string> names;
  for (const Port* p : ports)
    for (int k = 0; k < p->size(); ++k) names.push_back(p->name() + "[" + std::to_string(k) + "]");
  return names;
}

void CheckOptions(const LinearizeOptions& o) {
  if (!(o.relative_step > 0) || !std::isfinite(o.relative_step))
    throw std::invalid_argument(
        "LinearizeOptions.relative_step = " + FormatNumber(o.relative_step) + ", must be > 0");
  if (!(o.tolerance > 0))
    throw std::invalid_argument("LinearizeOptions.tolerance = " + FormatNumber(o.tolerance) +
                                ", must be > 0");
}

// The input values of `ports` in the context, concatenated, and a setter for them.
struct HeldInputs {
  std::vector<const InputPort*> ports;
  Vector Values(const Context& context) const {
    int size = 0;
    for (const InputPort* p : ports) size += p->size();
    Vector u(size);
    int at = 0;
    for (const InputPort* p : ports) {
      u.segment(at, p->size()) = context.fixed_input(p->index());
      at += p->size();
    }
    return u;
  }
  void Set(Context& context, const Vector& u) const {
    int at = 0;
    for (const InputPort* p : ports) {
      context.FixInputPort(p->index(), u.segment(at, p->size()));
      at += p->size();
    }
  }
};

}  // namespace

Vector AdvancePeriodicMap(const System& system, const Context& context, double period_s,
                          const Vector& z0, int periods, const SimulatorConfig& simulator) {
  const PeriodicStart start(system, context, period_s, simulator);
  if (z0.size() != start.z0().size())
    throw std::invalid_argument("AdvancePeriodicMap: z0 has " + std::to_string(z0.size()) +
                                " entries, the state " + std::to_string(start.z0().size()));
  return start.Advance(z0, periods);
}

std::vector<std::string> StateNames(const System& system) {
  const Program& p = system.program();
  std::vector<std::string> names(p.num_continuous + p.num_discrete);
  const std::string root = system.path() + "/";
  for (const LeafSlot& slot : p.slots) {
    std::string path = slot.leaf->path();
    if (path.rfind(root, 0) == 0) path = path.substr(root.size());
    for (int i = 0; i < slot.xc.size; ++i)
      names[slot.xc.begin + i] = path + "." + slot.leaf->continuous_state_name(i);
    for (int i = 0; i < slot.xd.size; ++i)
      names[p.num_continuous + slot.xd.begin + i] = path + "." + slot.leaf->discrete_state_name(i);
  }
  return names;
}

double LinearModel::EquilibriumMiss(std::string* state) const {
  const Vector miss = discrete() ? Vector(f0 - x0) : f0;
  if (miss.size() == 0) return 0;
  Eigen::Index worst = 0;
  const double m = miss.cwiseAbs().maxCoeff(&worst);
  if (state)
    *state = worst < static_cast<Eigen::Index>(state_names.size()) ? state_names[worst] : "";
  return m;
}

void LinearModel::CheckEquilibrium(double tolerance) const {
  std::string state;
  const double miss = EquilibriumMiss(&state);
  if (miss <= tolerance) return;
  throw std::runtime_error("not an equilibrium: state '" + state + "' has " +
                           (discrete() ? "x(k+1) - x(k) = " : "dx/dt = ") + FormatNumber(miss) +
                           " > " + FormatNumber(tolerance) + " (the affine term f0 of the model)");
}

LinearModel Linearize(const System& system, const Context& context,
                      const std::vector<std::string>& inputs,
                      const std::vector<std::string>& outputs, const LinearizeOptions& options) {
  CheckOptions(options);
  if (&context.system() != &system)
    throw std::invalid_argument("Linearize: the context belongs to " + context.system().path() +
                                ", not to " + system.path());
  context.CheckInputsFixed();
  const Program& p = system.program();
  const bool continuous = p.num_continuous > 0;
  double period = 0, offset = 0;
  for (const ScheduledEvent& ev : p.events) {
    if (!p.slots[ev.slot].leaf->periodic_events()[ev.event].update)
      continue;  // publishes: no state
    if (continuous)
      throw std::invalid_argument(
          "Linearize: " + system.path() + " has continuous state and a periodic update (of '" +
          p.slots[ev.slot].leaf->path() + "'): a sampled-data system; use LinearizePeriodicMap");
    if (period > 0 && (ev.period_s != period || ev.offset_s != offset))
      throw std::invalid_argument("Linearize: " + system.path() +
                                  " has updates of more than one period or offset (" +
                                  FormatNumber(period) + " s and " + FormatNumber(ev.period_s) +
                                  " s): use LinearizePeriodicMap over their common period");
    period = ev.period_s;
    offset = ev.offset_s;
  }
  HeldInputs u_ports;
  for (int i : PortIndices(inputs, system.num_input_ports(),
                           [&](const std::string& n) { return system.get_input_port(n).index(); }))
    u_ports.ports.push_back(&system.get_input_port(i));
  std::vector<const OutputPort*> y_ports;
  for (int i : PortIndices(outputs, system.num_output_ports(),
                           [&](const std::string& n) { return system.get_output_port(n).index(); }))
    y_ports.push_back(&system.get_output_port(i));

  LinearModel m;
  m.period_s = period;
  m.time_s = context.time();
  const std::vector<std::string> all_names = StateNames(system);
  m.state_names.assign(all_names.begin() + (continuous ? 0 : p.num_continuous),
                       continuous ? all_names.begin() + p.num_continuous : all_names.end());
  m.input_names = EntryNames(u_ports.ports);
  m.output_names = EntryNames(y_ports);
  const int nx = continuous ? p.num_continuous : p.num_discrete;
  m.x0 = continuous ? context.continuous_state() : context.discrete_state();
  m.u0 = u_ports.Values(context);
  int ny = 0;
  for (const OutputPort* y : y_ports) ny += y->size();

  auto work = context.Clone();
  // [f(x, u); g(x, u)] at a point w = [x; u].
  auto f = [&](const Vector& w) {
    (continuous ? work->upd_continuous_state() : work->upd_discrete_state()) = w.head(nx);
    u_ports.Set(*work, w.tail(w.size() - nx));
    Vector out(nx + ny), next;
    if (continuous) {
      system.CalcTimeDerivatives(*work, &next);
    } else {
      system.CalcDiscreteUpdate(*work, &next);
    }
    out.head(nx) = next;
    int at = nx;
    for (const OutputPort* y : y_ports) {
      out.segment(at, y->size()) = system.EvalOutput(*work, *y);
      at += y->size();
    }
    return out;
  };
  Vector w0(nx + m.u0.size());
  w0 << m.x0, m.u0;
  const Vector f_at_w0 = f(w0);
  std::vector<std::string> f_names;
  for (const std::string& x : m.state_names)
    f_names.push_back(std::string(continuous ? "dx/dt " : "x(k+1) ") + x);
  for (const std::string& y : m.output_names) f_names.push_back("y " + y);
  CheckFinitePoint("Linearize", m, f_at_w0, f_names);
  m.f0 = f_at_w0.head(nx);
  m.y0 = f_at_w0.tail(ny);
  const internal::Differences d = CentralDifferences(f, w0, nx + ny, options);
  const Eigen::Index nu = m.u0.size();
  m.A = d.value.topLeftCorner(nx, nx);
  m.B = d.value.topRightCorner(nx, nu);
  m.C = d.value.bottomLeftCorner(ny, nx);
  m.D = d.value.bottomRightCorner(ny, nu);
  const char* dx = continuous ? "dx/dt" : "x(k+1)";
  Judge(m, d,
        {{&m.A, 0, 0, &m.state_names, &m.state_names, dx, "x"},
         {&m.B, 0, nx, &m.state_names, &m.input_names, dx, "u"},
         {&m.C, nx, 0, &m.output_names, &m.state_names, "y", "x"},
         {&m.D, nx, nx, &m.output_names, &m.input_names, "y", "u"}},
        options);
  return m;
}

LinearModel LinearizePeriodicMap(const System& system, const Context& context, double period_s,
                                 const PeriodicMapOptions& options) {
  CheckOptions(options.differences);
  if (!(period_s > 0) || !std::isfinite(period_s))
    throw std::invalid_argument("LinearizePeriodicMap: period_s = " + FormatNumber(period_s) +
                                ", must be > 0");
  if (&context.system() != &system)
    throw std::invalid_argument("LinearizePeriodicMap: the context belongs to " +
                                context.system().path() + ", not to " + system.path());
  context.CheckInputsFixed();
  const Program& p = system.program();
  const int nz = p.num_continuous + p.num_discrete;
  HeldInputs u_ports;
  for (const std::string& n : options.inputs) u_ports.ports.push_back(&system.get_input_port(n));

  const PeriodicStart start(system, context, period_s, options.simulator);
  LinearModel m;
  m.period_s = period_s;
  m.time_s = start.t0;
  m.state_names = StateNames(system);
  m.input_names = EntryNames(u_ports.ports);
  m.x0 = start.z0();
  m.u0 = u_ports.Values(*start.context);
  auto map = [&](const Vector& w) {
    return start.Advance(w.head(nz), 1, [&](Context& c) { u_ports.Set(c, w.tail(w.size() - nz)); });
  };
  Vector w0(nz + m.u0.size());
  w0 << m.x0, m.u0;
  m.f0 = map(w0);
  std::vector<std::string> f_names;
  for (const std::string& z : m.state_names) f_names.push_back("z(k+1) " + z);
  CheckFinitePoint("LinearizePeriodicMap", m, m.f0, f_names);
  const internal::Differences d = CentralDifferences(map, w0, nz, options.differences);
  m.A = d.value.leftCols(nz);
  m.B = d.value.rightCols(m.u0.size());
  m.C.resize(0, nz);
  m.D.resize(0, m.u0.size());
  m.y0.resize(0);
  Judge(m, d,
        {{&m.A, 0, 0, &m.state_names, &m.state_names, "z(k+1)", "z(k)"},
         {&m.B, 0, nz, &m.state_names, &m.input_names, "z(k+1)", "u"}},
        options.differences);
  return m;
}

std::vector<Mode> Modes(const LinearModel& model, double min_share) {
  const Eigen::Index n = model.A.rows();
  std::vector<Mode> modes;
  if (n == 0) return modes;
  Eigen::EigenSolver<Matrix> eig(model.A, true);
  if (eig.info() != Eigen::Success)
    throw std::runtime_error("Modes: the eigenvalue solver did not converge");
  const Eigen::MatrixXcd V = eig.eigenvectors();
  const Eigen::MatrixXcd W = V.fullPivLu().inverse();  // rows: left eigenvectors, wᵢ vⱼ = δᵢⱼ
  for (Eigen::Index k = 0; k < n; ++k) {
    const std::complex<double> lambda = eig.eigenvalues()[k];
    if (lambda.imag() < 0) continue;  // its conjugate is listed
    Mode mode;
    mode.eigenvalue = lambda;
    mode.conjugate_pair = lambda.imag() > 0;
    if (model.discrete()) {
      mode.s = std::abs(lambda) > 0
                   ? std::log(lambda) / model.period_s
                   : std::complex<double>(-std::numeric_limits<double>::infinity(), 0);
      mode.magnitude = std::abs(lambda);
    } else {
      mode.s = lambda;
      mode.magnitude = lambda.real();
    }
    mode.frequency_hz = std::abs(mode.s.imag()) / (2 * M_PI);
    mode.neutral = std::abs(lambda - (model.discrete() ? 1.0 : 0.0)) <= kNeutralTolerance;
    Vector share(n);
    for (Eigen::Index i = 0; i < n; ++i) share[i] = std::abs(V(i, k) * W(k, i));
    const double total = share.sum();
    if (total > 0) share /= total;
    std::vector<Eigen::Index> order(n);
    for (Eigen::Index i = 0; i < n; ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return share[a] > share[b]; });
    for (Eigen::Index i : order) {
      if (share[i] < min_share) break;
      const std::string name = i < static_cast<Eigen::Index>(model.state_names.size())
                                   ? model.state_names[i]
                                   : "x[" + std::to_string(i) + "]";
      mode.states.emplace_back(name, share[i]);
    }
    modes.push_back(std::move(mode));
  }
  // Neutral last, the others least stable first; ties in the solver's order. (Sorted by index, not
  // with std::stable_sort, whose temporary buffer GCC 12's ASan reports as a new/free mismatch.)
  std::vector<std::size_t> order(modes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (modes[a].neutral != modes[b].neutral) return modes[b].neutral;
    if (modes[a].magnitude != modes[b].magnitude) return modes[a].magnitude > modes[b].magnitude;
    return a < b;
  });
  std::vector<Mode> sorted;
  sorted.reserve(modes.size());
  for (std::size_t i : order) sorted.push_back(std::move(modes[i]));
  return sorted;
}

Stability AssessStability(const Eigen::VectorXcd& lambda, bool discrete) {
  Stability s;
  const double none = discrete ? 0 : -std::numeric_limits<double>::infinity();
  s.spectral_radius = s.loop_radius = none;
  for (const std::complex<double>& l : lambda) {
    const double measure = discrete ? std::abs(l) : l.real();
    s.spectral_radius = std::max(s.spectral_radius, measure);
    if (std::abs(l - (discrete ? 1.0 : 0.0)) <= kNeutralTolerance) {
      ++s.num_neutral;
    } else {
      s.loop_radius = std::max(s.loop_radius, measure);
    }
  }
  const double limit = discrete ? 1 : 0;
  s.stable = s.loop_radius < limit && s.spectral_radius <= limit + kNeutralTolerance;
  return s;
}

Stability AssessStability(const LinearModel& model) {
  return AssessStability(
      model.A.rows() ? Eigen::VectorXcd(model.A.eigenvalues()) : Eigen::VectorXcd(),
      model.discrete());
}

double StabilityMeasure(const LinearModel& model) { return AssessStability(model).spectral_radius; }

bool IsStable(const LinearModel& model) { return AssessStability(model).stable; }

}  // namespace blocksim
