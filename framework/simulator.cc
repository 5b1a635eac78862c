#include "framework/simulator.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <sstream>

#include "framework/leaf_context.h"
#include "framework/leaf_system.h"
#include "framework/program.h"

namespace blocksim {

const NameTable<IntegrationScheme>& IntegrationSchemeNames() {
  static const NameTable<IntegrationScheme> names = {{IntegrationScheme::kRk4, "rk4"},
                                                     {IntegrationScheme::kRk45, "rk45"}};
  return names;
}

IntegrationScheme ParseIntegrationScheme(const std::string& name) {
  return ParseName(IntegrationSchemeNames(), name, "integrator");
}

std::string ToString(IntegrationScheme scheme) { return NameOf(IntegrationSchemeNames(), scheme); }

namespace {
std::unique_ptr<IntegratorBase> MakeIntegrator(const SimulatorConfig& config) {
  if (config.scheme == IntegrationScheme::kRk4) {
    return std::make_unique<Rk4Integrator>(config.rk4_step_s);
  }
  return std::make_unique<Rk45Integrator>(config.rk45);
}

std::string Num(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}
}  // namespace

Simulator::Simulator(const System& system, SimulatorConfig config)
    : Simulator(system, system.CreateDefaultContext(), config) {}

Simulator::Simulator(const System& system, std::unique_ptr<Context> context, SimulatorConfig config)
    : system_(system),
      program_(system.program()),
      context_(std::move(context)),
      config_(config),
      integrator_(MakeIntegrator(config)),
      rhs_(program_, *context_) {
  if (&context_->system() != &system) {
    throw std::invalid_argument("Simulator: the context belongs to " + context_->system().path() +
                                ", not to " + system.path());
  }
  for (int e = 0; e < static_cast<int>(program_.events.size()); ++e) {
    const ScheduledEvent& ev = program_.events[e];
    auto same = [&](const EventGroup& g) { return g.period_s == ev.period_s && g.offset_s == ev.offset_s; };
    auto g = std::find_if(groups_.begin(), groups_.end(), same);
    if (g == groups_.end()) g = groups_.insert(groups_.end(), {ev.period_s, ev.offset_s, {}});
    g->events.push_back(e);
  }
  updated_slots_.reserve(program_.slots.size());
}

void Simulator::Rhs::operator()(double t, const Vector& x, Vector& xdot) {
  context_.time_ = t;
  if (&x != &context_.xc_) context_.xc_ = x;  // an integrator's stage built in place needs no copy
  program_.CalcDerivatives(context_, xdot.data());
}

double Simulator::EventTime(std::size_t group, std::int64_t k) const {
  return static_cast<double>(k) * groups_[group].period_s + groups_[group].offset_s;
}

double Simulator::NextEventTime() const {
  double next = std::numeric_limits<double>::infinity();
  for (std::size_t g = 0; g < next_k_.size(); ++g) next = std::min(next, EventTime(g, next_k_[g]));
  return next;
}

void Simulator::Initialize() {
  context_->CheckInputsFixed();
  const double t0 = context_->time_;
  if (!std::isfinite(t0)) throw std::invalid_argument("Simulator: the context's time is not finite");
  CheckEventSchedules(t0, t0);
  x_ = context_->xc_;
  if (!x_.allFinite()) ThrowNonFinite(t0, x_);
  next_k_.resize(groups_.size());
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    auto k = static_cast<std::int64_t>(std::ceil((t0 - groups_[g].offset_s) / groups_[g].period_s));
    while (EventTime(g, k) < t0) ++k;
    while (EventTime(g, k - 1) >= t0) --k;
    next_k_[g] = k;
  }
  next_event_time_ = NextEventTime();
  if (!program_.initialization_slots.empty()) {
    program_.CalcEventOutputs(*context_);
    context_->xd_next_ = context_->xd_;
    for (int s : program_.initialization_slots) {
      const LeafSlot& slot = program_.slots[s];
      (slot.leaf->*slot.leaf->initialization_update())(
          LeafContext(*context_, slot),
          VectorRef(context_->xd_next_.data() + slot.xd.begin, slot.xd.size));
    }
    CommitDiscrete(program_.initialization_slots);
  }
  initialized_ = true;
}

void Simulator::CommitDiscrete(const std::vector<int>& slots) {
  if (!context_->xd_next_.allFinite()) {  // one vectorised check; the culprit search is rare
    for (int s : slots) {
      const Segment& xd = program_.slots[s].xd;
      for (int i = 0; i < xd.size; ++i) {
        if (!std::isfinite(context_->xd_next_[xd.begin + i])) {
          throw SimulationError("simulation stopped at t = " + Num(context_->time_) +
                                    ": discrete update of block '" + program_.slots[s].leaf->path() +
                                    "' made its discrete state " + std::to_string(i) + " " +
                                    Num(context_->xd_next_[xd.begin + i]),
                                context_->time_);
        }
      }
    }
  }
  context_->xd_.swap(context_->xd_next_);
  program_.RefreshSampledOutputs(*context_);
  ++num_discrete_updates_;
}

void Simulator::HandleEventsAt(double t) {
  ++num_event_times_;
  context_->time_ = t;
  context_->xc_ = x_;
  program_.CalcEventOutputs(*context_);
  // Publishes and updates all read the pre-event context; updates are committed together.
  updated_slots_.clear();
  bool copied = false;
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    if (EventTime(g, next_k_[g]) > t) continue;
    for (int e : groups_[g].events) {
      const ScheduledEvent& ev = program_.events[e];
      const LeafSlot& slot = program_.slots[ev.slot];
      const auto& event = slot.leaf->periodic_events()[ev.event];
      if (event.publish) {
        (slot.leaf->*event.publish)(LeafContext(*context_, slot), *context_->records_[ev.slot]);
      } else {
        if (!copied) context_->xd_next_ = context_->xd_;
        copied = true;
        (slot.leaf->*event.update)(LeafContext(*context_, slot),
                                   VectorRef(context_->xd_next_.data() + slot.xd.begin, slot.xd.size));
        updated_slots_.push_back(ev.slot);
      }
    }
    ++next_k_[g];
  }
  next_event_time_ = NextEventTime();
  if (copied) CommitDiscrete(updated_slots_);
  if (monitor_) monitor_(*context_);
}

void Simulator::AdvanceTo(double t_final) {
  if (!std::isfinite(t_final)) throw std::invalid_argument("AdvanceTo: t_final is not finite");
  if (t_final < context_->time_) {
    throw std::invalid_argument("AdvanceTo(" + Num(t_final) + ") is in the past: the context is at t = " +
                                Num(context_->time_));
  }
  CheckEventSchedules(context_->time_, t_final);
  if (!initialized_) Initialize();
  x_ = context_->xc_;  // the user may have edited the state or inputs between calls
  program_.RefreshSampledOutputs(*context_);
  // Reserve log memory for the publishes this call will make.
  for (std::size_t e = 0; e < program_.events.size(); ++e) {
    const ScheduledEvent& ev = program_.events[e];
    const auto& event = program_.slots[ev.slot].leaf->periodic_events()[ev.event];
    if (event.publish && context_->records_[ev.slot]) {
      const double n = std::floor((t_final - context_->time_) / ev.period_s) + 2;
      program_.slots[ev.slot].leaf->ReserveRecords(*context_->records_[ev.slot],
                                                   static_cast<std::size_t>(n));
    }
  }
  double t = context_->time_;
  x_reached_ = x_;
  // Whatever stops the run (a block's or the monitor's exception, a non-finite state), the
  // context keeps the last time and state the run reached whole — the start of the interval
  // being integrated, or the event time — not an integrator's stage.
  struct KeepReachedStateOnThrow {
    Simulator& sim;
    const double& t;
    const int exceptions_before = std::uncaught_exceptions();
    ~KeepReachedStateOnThrow() {
      if (std::uncaught_exceptions() == exceptions_before) return;
      sim.context_->time_ = t;
      sim.context_->xc_ = sim.x_reached_;
    }
  } keep_on_throw{*this, t};
  try {
    while (t < t_final) {
      const double t_event = next_event_time_;
      if (t_event <= t) {
        HandleEventsAt(t);
        continue;
      }
      const double t_stop = std::min(t_event, t_final);
      if (program_.num_continuous > 0) integrator_->Integrate(rhs_, t, t_stop, x_);
      x_reached_ = x_;
      t = t_stop;
    }
  } catch (const NonFiniteStateError& e) {
    ThrowNonFinite(e.t, e.x);
  } catch (const StepTooSmallError& e) {
    ThrowStepTooSmall(e);
  }
  context_->time_ = t;
  context_->xc_ = x_;
}

// Every schedule's events up to t_final must be countable, as the RK4 steps are (an index
// below 2^53, exact in a double), and each must move the time: events every 5e-324 s at t = 3
// would hold the run at one instant for ever. Refused before anything runs (or is reserved),
// naming a block.
void Simulator::CheckEventSchedules(double t, double t_final) const {
  constexpr double kMaxIndex = 9007199254740992.0;  // 2^53
  for (const EventGroup& g : groups_) {
    const double last_index = (std::abs(t_final) + std::abs(g.offset_s)) / g.period_s;
    const bool moves = t_final + g.period_s > t_final && t + g.period_s > t;
    if (last_index <= kMaxIndex && moves) continue;
    const std::string who = program_.slots[program_.events[g.events.front()].slot].leaf->path();
    const std::string what = "AdvanceTo(" + Num(t_final) + ") from t = " + Num(t) +
                             ": the events of '" + who + "' every " + Num(g.period_s) + " s ";
    if (t + g.period_s > t && last_index > kMaxIndex)
      throw std::invalid_argument(what + "number " + Num(last_index) +
                                  " by then, more than the 2^53 = 9.0e15 a run can count");
    throw std::invalid_argument(what + "do not move the time there (a period below its " +
                                "resolution): give the block a period a run can step through");
  }
  // RK4 counts its steps per interval between events; the whole call is bounded as one.
  if (config_.scheme == IntegrationScheme::kRk4 && program_.num_continuous > 0 &&
      (t_final - t) / config_.rk4_step_s > kMaxIndex)
    throw std::invalid_argument("AdvanceTo(" + Num(t_final) + ") from t = " + Num(t) + ": " +
                                Num((t_final - t) / config_.rk4_step_s) + " RK4 steps of " +
                                Num(config_.rk4_step_s) +
                                " s, more than the 2^53 = 9.0e15 a run can count");
}

void Simulator::SkipEventsAtStart() {
  if (!initialized_) Initialize();
  const double t0 = context_->time_;
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    while (EventTime(g, next_k_[g]) <= t0) ++next_k_[g];
  }
  next_event_time_ = NextEventTime();
}

void Simulator::AdvanceToAfterEvents(double t_final) {
  AdvanceTo(t_final);
  if (next_event_time_ <= t_final) {
    x_ = context_->xc_;
    HandleEventsAt(t_final);
  }
}

void Simulator::ThrowNonFinite(double t, const Vector& x) {
  auto name_state = [&](const Vector& v, const char* what) -> std::string {
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      if (std::isfinite(v[i])) continue;
      const int s = program_.SlotOfContinuousIndex(static_cast<int>(i));
      const LeafSlot& slot = program_.slots[s];
      return std::string(what) + " " + std::to_string(i - slot.xc.begin) + " of block '" +
             slot.leaf->path() + "' is " + Num(v[i]);
    }
    return "";
  };
  std::string culprit = name_state(x, "continuous state");
  if (culprit.empty()) {
    Vector xdot(x.size());
    rhs_(t, x, xdot);
    culprit = name_state(xdot, "the derivative of continuous state");
  }
  if (culprit.empty()) {
    // Every state and derivative is finite: what went bad was a trial step of RK45 (a stage, or
    // its error estimate overflowing the tolerances' scale).
    culprit = "a trial step's error estimate was not finite though every state and derivative is";
    if (config_.scheme == IntegrationScheme::kRk45) {
      culprit += " (rtol " + Num(config_.rk45.rtol) + ", atol " + Num(config_.rk45.atol) +
                 ": an atol this small makes the error of a state near 0 overflow)";
    }
  }
  throw SimulationError("simulation stopped at t = " + Num(t) + ": " + culprit, t);
}

void Simulator::ThrowStepTooSmall(const StepTooSmallError& e) {
  Vector xdot(x_.size());
  rhs_(e.t, x_, xdot);
  Eigen::Index worst = 0;
  xdot.cwiseAbs().maxCoeff(&worst);
  const int s = program_.SlotOfContinuousIndex(static_cast<int>(worst));
  const LeafSlot& slot = program_.slots[s];
  throw SimulationError("simulation stopped at t = " + Num(e.t) + ": step size " + Num(e.h) +
                            " is below the minimum " + Num(config_.rk45.min_step_s) +
                            "; the largest derivative is continuous state " +
                            std::to_string(worst - slot.xc.begin) + " of block '" +
                            slot.leaf->path() + "' (" + Num(xdot[worst]) + ")",
                        e.t);
}

}  // namespace blocksim
