#include "framework/analysis/tune.h"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <map>
#include <stdexcept>

namespace blocksim {

void TuneParameter::Validate() const {
  const std::string who = "tuning parameter '" + name + "'";
  if (!std::isfinite(lower) || !std::isfinite(upper))
    throw std::invalid_argument(who + ": bounds must be finite");
  if (!(lower < upper)) {
    throw std::invalid_argument(who + ": lower " + FormatNumber(lower) + " must be below upper " +
                                FormatNumber(upper));
  }
  if (log_scale && !(lower > 0)) {
    throw std::invalid_argument(who + ": a log scale needs a positive range, lower is " +
                                FormatNumber(lower));
  }
}

const NameTable<TuneAlgorithm>& TuneAlgorithmNames() {
  static const NameTable<TuneAlgorithm> names = {
      {TuneAlgorithm::kDirectL, "direct_l"}, {TuneAlgorithm::kCrs2, "crs2"},
      {TuneAlgorithm::kIsres, "isres"},      {TuneAlgorithm::kCobyla, "cobyla"},
      {TuneAlgorithm::kBobyqa, "bobyqa"},    {TuneAlgorithm::kSbplx, "sbplx"}};
  return names;
}

bool IsGlobal(TuneAlgorithm algorithm) {
  return algorithm == TuneAlgorithm::kDirectL || algorithm == TuneAlgorithm::kCrs2 ||
         algorithm == TuneAlgorithm::kIsres;
}

void TuneOptions::Validate() const {
  if (!IsGlobal(global.algorithm)) {
    throw std::invalid_argument(std::string("global stage: '") +
                                NameOf(TuneAlgorithmNames(), global.algorithm) +
                                "' is a local algorithm (global: direct_l, crs2, isres)");
  }
  if (IsGlobal(local.algorithm)) {
    throw std::invalid_argument(std::string("local stage: '") +
                                NameOf(TuneAlgorithmNames(), local.algorithm) +
                                "' is a global algorithm (local: cobyla, bobyqa, sbplx)");
  }
  if (global.evaluations < 0 || local.evaluations < 0)
    throw std::invalid_argument("a stage's evaluations must be >= 0");
  if (global.evaluations + local.evaluations == 0)
    throw std::invalid_argument("no evaluations: give the global or the local stage a budget");
  if (!(local_step > 0 && local_step <= 1))
    throw std::invalid_argument("local_step = " + FormatNumber(local_step) + ", must be in (0, 1]");
  if (!(local_tolerance > 0 && local_tolerance <= 1)) {
    throw std::invalid_argument("local_tolerance = " + FormatNumber(local_tolerance) +
                                ", must be in (0, 1]");
  }
}

bool TuneEvaluation::Feasible() const { return constraint <= 0 && std::isfinite(objective); }

const TuneRecord& TuneResult::Best() const {
  if (!Found()) {
    throw std::runtime_error("no feasible candidate in " + std::to_string(records.size()) +
                             " evaluations");
  }
  return records[best];
}

namespace {

nlopt_algorithm NloptAlgorithm(TuneAlgorithm a) {
  switch (a) {
    case TuneAlgorithm::kDirectL:
      return NLOPT_GN_ORIG_DIRECT_L;  // the original: constraints
    case TuneAlgorithm::kCrs2:
      return NLOPT_GN_CRS2_LM;
    case TuneAlgorithm::kIsres:
      return NLOPT_GN_ISRES;
    case TuneAlgorithm::kCobyla:
      return NLOPT_LN_COBYLA;
    case TuneAlgorithm::kBobyqa:
      return NLOPT_LN_BOBYQA;
    case TuneAlgorithm::kSbplx:
      return NLOPT_LN_SBPLX;
  }
  return NLOPT_LN_COBYLA;
}

// The search runs in the unit box: u ∈ [0, 1] per parameter, mapped linearly or on a log scale.
class Search {
 public:
  Search(const std::vector<TuneParameter>& parameters, const TuneObjective& objective,
         const std::function<void(const TuneResult&)>& on_record)
      : parameters_(parameters), objective_(objective), on_record_(on_record) {}

  std::vector<double> Values(const double* u) const {
    std::vector<double> x(parameters_.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      const TuneParameter& p = parameters_[i];
      const double t = std::clamp(u[i], 0.0, 1.0);
      const double v = p.log_scale ? std::exp(std::log(p.lower) + t * std::log(p.upper / p.lower))
                                   : p.lower + t * (p.upper - p.lower);
      x[i] = std::clamp(v, p.lower, p.upper);
    }
    return x;
  }

  std::vector<double> Unit(const std::vector<double>& x) const {
    std::vector<double> u(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      const TuneParameter& p = parameters_[i];
      u[i] = p.log_scale ? std::log(x[i] / p.lower) / std::log(p.upper / p.lower)
                         : (x[i] - p.lower) / (p.upper - p.lower);
    }
    return u;
  }

  // The record of the candidate at u, evaluating it unless it was; null once the stage's
  // budget is spent (DIRECT would finish its sweep past NLopt's maxeval: the budget is ours).
  const TuneRecord* At(const double* u) {
    std::vector<double> x = Values(u);
    if (const auto known = seen_.find(x); known != seen_.end())
      return &result_.records[known->second];
    if (stage_evaluations_ >= budget_) return nullptr;
    ++stage_evaluations_;
    TuneRecord r;
    r.index = static_cast<int>(result_.records.size());
    r.stage = stage_;
    r.evaluation = objective_(r.index, x);
    r.values = std::move(x);
    seen_[r.values] = r.index;
    const TuneEvaluation& e = r.evaluation;
    if (std::isfinite(e.objective)) worst_finite_ = std::max(worst_finite_, e.objective);
    if (e.Feasible() && (!result_.Found() || e.objective < result_.Best().evaluation.objective))
      result_.best = r.index;
    result_.records.push_back(std::move(r));
    if (on_record_) on_record_(result_);
    return &result_.records.back();
  }

  // The objective an infeasible candidate without one shows the optimizer.
  double Placeholder() const { return std::isfinite(worst_finite_) ? worst_finite_ : 0.0; }

  // At(u), or null once the stage stops (its budget spent, or the objective threw: kept for Run).
  const TuneRecord* Evaluate(const double* u, nlopt_opt opt) {
    const TuneRecord* r = nullptr;
    if (!stopping_) {
      try {
        r = At(u);
      } catch (...) {
        error_ = std::current_exception();
      }
      stopping_ = r == nullptr;
    }
    if (stopping_ && can_force_stop_) nlopt_force_stop(opt);
    return r;
  }

  // What the optimizer sees. An exception or the end of the budget stops the stage: later
  // calls evaluate nothing, and the optimizer is told to stop — except DIRECT, which NLopt 2.7
  // crashes on when stopped at its first point: it is left to finish its sweep of placeholders.
  double Objective(const double* u, nlopt_opt opt) {
    const TuneRecord* r = Evaluate(u, opt);
    if (r == nullptr || !std::isfinite(r->evaluation.objective)) return Placeholder();
    return r->evaluation.objective;
  }
  double Constraint(const double* u, nlopt_opt opt) {
    const TuneRecord* r = Evaluate(u, opt);
    if (r == nullptr) return 1;
    // Infeasible without a violated constraint (no objective, a NaN constraint): violated by 1.
    const TuneEvaluation& e = r->evaluation;
    return e.Feasible() || e.constraint > 0 ? e.constraint : 1;
  }

  // One stage from u (in and out: where it ended).
  void Run(int stage, const TuneStage& s, const TuneOptions& options, std::vector<double>& u) {
    stage_ = stage;
    stage_evaluations_ = 0;
    budget_ = s.evaluations;
    stopping_ = false;
    can_force_stop_ = s.algorithm != TuneAlgorithm::kDirectL;
    const unsigned n = static_cast<unsigned>(u.size());
    nlopt_opt opt = nlopt_create(NloptAlgorithm(s.algorithm), n);
    nlopt_opt outer = nullptr;  // AUGLAG around an algorithm that takes no constraint
    std::vector<double> lower(n, 0.0), upper(n, 1.0), step(n, options.local_step);
    nlopt_set_lower_bounds(opt, lower.data());
    nlopt_set_upper_bounds(opt, upper.data());
    struct Call {
      Search* search;
      nlopt_opt* opt;
    };
    Call call{this, &opt};
    auto objective = [](unsigned, const double* x, double*, void* data) {
      auto* c = static_cast<Call*>(data);
      return c->search->Objective(x, *c->opt);
    };
    auto constraint = [](unsigned, const double* x, double*, void* data) {
      auto* c = static_cast<Call*>(data);
      return c->search->Constraint(x, *c->opt);
    };
    if (!IsGlobal(s.algorithm)) {  // a global stage stops at its budget
      nlopt_set_initial_step(opt, step.data());
      nlopt_set_xtol_abs1(opt, options.local_tolerance);
    }
    if (options.constrained &&
        nlopt_add_inequality_constraint(opt, constraint, &call, 0) != NLOPT_SUCCESS) {
      // No constraints in CRS2, BOBYQA or Sbplx: an augmented Lagrangian around it (which copies
      // it).
      nlopt_set_min_objective(opt, objective, &call);
      outer = nlopt_create(NLOPT_AUGLAG, n);
      nlopt_set_lower_bounds(outer, lower.data());
      nlopt_set_upper_bounds(outer, upper.data());
      nlopt_add_inequality_constraint(outer, constraint, &call, 0);
      nlopt_set_local_optimizer(outer, opt);
      nlopt_destroy(opt);
      opt = outer;
    }
    nlopt_set_min_objective(opt, objective, &call);
    nlopt_set_maxeval(opt, s.evaluations);
    nlopt_srand(static_cast<unsigned long>(options.seed));
    double f = 0;
    nlopt_optimize(opt, u.data(), &f);  // its result code: the records say what was found
    nlopt_destroy(opt);
    if (error_) std::rethrow_exception(error_);
  }

  TuneResult& result() { return result_; }

 private:
  const std::vector<TuneParameter>& parameters_;
  const TuneObjective& objective_;
  const std::function<void(const TuneResult&)>& on_record_;
  TuneResult result_;
  std::map<std::vector<double>, int> seen_;
  double worst_finite_ = -std::numeric_limits<double>::infinity();
  int stage_ = 0, stage_evaluations_ = 0, budget_ = 0;
  bool stopping_ = false, can_force_stop_ = true;
  std::exception_ptr error_;
};

}  // namespace

TuneResult Tune(const std::vector<TuneParameter>& parameters, const TuneObjective& objective,
                const TuneOptions& options,
                const std::function<void(const TuneResult&)>& on_record) {
  if (parameters.empty()) throw std::invalid_argument("Tune: no parameters");
  for (const TuneParameter& p : parameters) p.Validate();
  options.Validate();
  Search search(parameters, objective, on_record);
  std::vector<double> u(parameters.size(), 0.5);  // the centre of the box
  if (options.global.evaluations > 0) search.Run(0, options.global, options, u);
  if (options.local.evaluations > 0) {
    // From the global stage's best, or where it came nearest to feasible.
    const TuneResult& r = search.result();
    if (r.Found()) {
      u = search.Unit(r.Best().values);
    } else if (!r.records.empty()) {
      const auto nearest = std::min_element(
          r.records.begin(), r.records.end(), [](const TuneRecord& a, const TuneRecord& b) {
            return a.evaluation.constraint < b.evaluation.constraint;
          });
      u = search.Unit(nearest->values);
    }
    search.Run(1, options.local, options, u);
  }
  return std::move(search.result());
}

}  // namespace blocksim
