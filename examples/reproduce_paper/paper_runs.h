#pragma once
// The runs of reproduce_paper: which scenario, variant and measurement chain each is, and the
// finished runs by those names.
#include <map>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "diagrams/experiment.h"

namespace blocksim {

struct Job {
  const Scenario* scenario;
  Variant variant;
  std::string sensors;  // its measurement chain, a SensorOptions::ByName name
  bool main = true;     // a run of the tables; else a comparison (ideal, ablation) of them
  bool tuned =
      false;  // with its variant's gains for the chain (--tuned-gains), else those in force
  /// The run's name in logs/ and the figures: SCENARIO_VARIANT, under SENSORS/ for a comparison.
  std::string Name() const;
};

/// The ablation's rows: each effect of the measurement chain alone, then all of them, as
/// (chain, label).
const std::vector<std::pair<std::string, std::string>>& AblationChains();
/// The variants the ablation runs.
const std::vector<std::string>& AblationVariants();

/// The runs --only selects: "SCENARIO" or "SCENARIO,VARIANT"; empty selects all 20. With a
/// measurement chain other than ideal, each is also run ideal (the tables show both), and the
/// sine's ablation variants with each effect alone and all together. `tuned`: the runs of the
/// tables have their variants' gains for the chain, and each is also run on the chain with the
/// gains in force (CONTROL.md's), as are the ideal and ablation runs. Longest runs first.
std::vector<Job> SelectJobs(const std::string& only, const std::string& sensors,
                            bool tuned = false);

/// The finished runs, by measurement chain, scenario and variant.
class Runs {
 public:
  Runs(const std::vector<Job>& jobs, const std::vector<RunResult>& results);
  /// The run, or null if it was not made.
  const RunResult* Find(const std::string& sensors, const std::string& scenario,
                        const std::string& variant, bool tuned = false) const;

 private:
  std::map<std::tuple<std::string, bool, std::string, std::string>, const RunResult*> runs_;
};

}  // namespace blocksim
