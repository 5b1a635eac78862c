#pragma once
// Tuning: a derivative-free search (NLopt) for the parameter values that minimise an objective
// subject to one inequality constraint, over a box of named parameters, each searched on a
// linear or a log scale. A global stage samples the whole box (DIRECT-L, CRS2 or ISRES), then a
// local stage (COBYLA, BOBYQA or Sbplx) starts from the global stage's best. A candidate is
// feasible when its constraint is <= 0 and its objective is finite; only a feasible candidate can
// be the best, whatever its objective. Candidates are evaluated one after the other in an order
// that depends only on the options and on the values the objective returns, so a caller whose
// objective is deterministic (its runs on fixed plants and seeds, on any number of threads) gets
// the same search every time, and one that stored the evaluations of an interrupted search
// replays them in the same order (the objective receives each candidate's index). Nothing here
// knows what an evaluation simulates.
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "framework/fields.h"

namespace blocksim {

struct TuneParameter {
  std::string name;
  double lower = 0, upper = 0;
  bool log_scale = false;  // searched in log(value): needs 0 < lower
  /// Throws std::invalid_argument naming the parameter: a bound not finite, lower >= upper, a
  /// log scale over a range that is not positive.
  void Validate() const;
};

enum class TuneAlgorithm { kDirectL, kCrs2, kIsres, kCobyla, kBobyqa, kSbplx };
/// "direct_l", "crs2", "isres" (global); "cobyla", "bobyqa", "sbplx" (local). DIRECT-L,
/// ISRES and COBYLA take the constraint themselves, the others inside NLopt's augmented
/// Lagrangian. BOBYQA (quadratic models) suits smooth objectives best.
const NameTable<TuneAlgorithm>& TuneAlgorithmNames();
bool IsGlobal(TuneAlgorithm algorithm);

struct TuneStage {
  TuneAlgorithm algorithm = TuneAlgorithm::kDirectL;
  int evaluations = 0;  // its budget; 0 skips the stage
};

struct TuneOptions {
  TuneStage global{TuneAlgorithm::kDirectL, 60};
  TuneStage local{TuneAlgorithm::kCobyla, 40};
  std::uint64_t seed = 0;  // CRS2's and ISRES's random choices
  /// false: the optimizer is not shown the constraint (an unconstrained problem: CRS2 and Sbplx
  /// then run as they are, not inside NLopt's augmented Lagrangian, which they need to take
  /// one). Only a feasible candidate can be the best either way.
  bool constrained = true;
  /// The local stage's first step and its stopping step, as fractions of each parameter's range
  /// (in its scale).
  double local_step = 0.1;
  double local_tolerance = 1e-4;
  /// Throws std::invalid_argument: a global algorithm in the local stage or the reverse, a
  /// negative budget, both budgets zero, a step or tolerance outside (0, 1].
  void Validate() const;
};

struct TuneEvaluation {
  double objective = std::numeric_limits<double>::quiet_NaN();
  double constraint = 0;  // feasible when <= 0
  std::string note;       // why it is infeasible, for the caller's reports
  bool Feasible() const;
};

struct TuneRecord {
  int index = 0;  // 0, 1, … in the order evaluated
  int stage = 0;  // 0 global, 1 local
  std::vector<double> values;
  TuneEvaluation evaluation;
};

struct TuneResult {
  std::vector<TuneRecord> records;
  /// The feasible record with the lowest objective (the first of equals); -1 if none is.
  int best = -1;
  bool Found() const { return best >= 0; }
  /// Throws std::runtime_error when no candidate was feasible.
  const TuneRecord& Best() const;
};

/// Evaluates candidate `index` (its values in the parameters' order and units). May throw: the
/// search stops and Tune rethrows once the optimizer has returned.
using TuneObjective = std::function<TuneEvaluation(int index, const std::vector<double>& values)>;

/// Searches `parameters` for the feasible candidate of least objective. `on_record` is called
/// after each evaluation with the result so far. An optimizer asking again for a candidate it
/// had is answered from the records, without a new evaluation. The objective an infeasible
/// candidate without a finite one shows the optimizer is the largest finite objective seen (its
/// infeasibility is the constraint's business).
TuneResult Tune(const std::vector<TuneParameter>& parameters, const TuneObjective& objective,
                const TuneOptions& options = {},
                const std::function<void(const TuneResult&)>& on_record = {});

}  // namespace blocksim
