#include "framework/analysis/periodic_start.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "framework/format.h"
#include "framework/leaf_system.h"
#include "framework/program.h"

namespace blocksim::internal {

namespace {

// Times within a billionth of a period are one: a time written as 0.3 means the event at
// 3 × 0.1, which is 0.30000000000000004.
constexpr double kSnap = 1e-9;

// The event time nearest t when one is within kSnap of a period of it, else t.
double SnapToEvent(const Program& p, double t, double period_s) {
  for (const ScheduledEvent& ev : p.events) {
    const double k = std::round((t - ev.offset_s) / ev.period_s);
    const double event_time = k * ev.period_s + ev.offset_s;
    if (std::abs(event_time - t) <= kSnap * period_s) return event_time;
  }
  return t;
}

const LeafSystem& LeafOf(const Program& p, const ScheduledEvent& ev) {
  return *p.slots[ev.slot].leaf;
}

// The discrete updates that recur in a run: not publishes, not events that fire once.
bool Recurs(const Program& p, const ScheduledEvent& ev) {
  return LeafOf(p, ev).periodic_events()[ev.event].update != nullptr &&
         ev.period_s < LeafSystem::kOncePeriod_s;
}

// The loop's sample, its fastest recurring update (null without one). T must be a whole number
// of it and of every update up to T long; slower ones (a disturbance's pulses) are a schedule of
// inputs, and the map a picture between their events.
const ScheduledEvent* CheckedSample(const Program& p, double period_s) {
  const ScheduledEvent* fastest = nullptr;
  for (const ScheduledEvent& ev : p.events) {
    if (!Recurs(p, ev)) continue;
    if (!fastest || ev.period_s < fastest->period_s) fastest = &ev;
    if (ev.period_s > period_s * (1 + kSnap)) continue;
    const double n = std::round(period_s / ev.period_s);
    if (std::abs(n * ev.period_s - period_s) > kSnap * period_s)
      throw std::invalid_argument("LinearizePeriodicMap: period_s = " + FormatNumber(period_s) +
                                  " is not a whole number of the periods of " +
                                  LeafOf(p, ev).path() + " (every " + FormatNumber(ev.period_s) +
                                  " s): the map would differ from one period to the next");
  }
  if (fastest && fastest->period_s > period_s * (1 + kSnap))
    throw std::invalid_argument(
        "LinearizePeriodicMap: period_s = " + FormatNumber(period_s) +
        " is shorter than the loop's sample (" + LeafOf(p, *fastest).path() + ", every " +
        FormatNumber(fastest->period_s) + " s): a map over part of a sample is not the loop's");
  return fastest;
}

// The first time of the sample's schedule at or after t (t itself when it is one, to kSnap).
double NextSample(const ScheduledEvent& sample, double t) {
  const double k = std::ceil((t - sample.offset_s) / sample.period_s - kSnap);
  return k * sample.period_s + sample.offset_s;
}

}  // namespace

PeriodicStart::PeriodicStart(const System& system, const Context& context, double period_s,
                             const SimulatorConfig& config)
    : system(system), period_s(period_s), config(config), context(context.Clone()) {
  const Program& p = system.program();
  const ScheduledEvent* sample = CheckedSample(p, period_s);
  const double at = sample ? NextSample(*sample, context.time()) : context.time();
  t0 = std::max(context.time(), SnapToEvent(p, at, period_s));
  Simulator sim(system, context.Clone(), config);
  sim.AdvanceToAfterEvents(t0);
  this->context->set_time(t0);
  this->context->upd_continuous_state() = sim.get_context().continuous_state();
  this->context->upd_discrete_state() = sim.get_context().discrete_state();
}

Vector PeriodicStart::z0() const {
  Vector z(context->continuous_state().size() + context->discrete_state().size());
  z << context->continuous_state(), context->discrete_state();
  return z;
}

Vector PeriodicStart::Advance(const Vector& z, int periods,
                              const std::function<void(Context&)>& prepare) const {
  const Program& p = system.program();
  const int nc = p.num_continuous;
  auto c = context->Clone();
  c->upd_continuous_state() = z.head(nc);
  c->upd_discrete_state() = z.tail(z.size() - nc);
  if (prepare) prepare(*c);
  Simulator sim(system, std::move(c), config);
  sim.SkipEventsAtStart();
  sim.AdvanceToAfterEvents(SnapToEvent(p, t0 + periods * period_s, period_s));
  Vector out(z.size());
  out << sim.get_context().continuous_state(), sim.get_context().discrete_state();
  return out;
}

}  // namespace blocksim::internal
