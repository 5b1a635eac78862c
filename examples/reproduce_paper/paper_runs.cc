#include "examples/reproduce_paper/paper_runs.h"

#include <algorithm>

namespace blocksim {

std::string Job::Name() const {
  const std::string run = scenario->name + "_" + VariantName(variant);
  return main ? run : sensors + "/" + run;
}

const std::vector<std::pair<std::string, std::string>>& AblationChains() {
  static const std::vector<std::pair<std::string, std::string>> chains = {
      {"ideal", "none (ideal)"},         {"encoders", "encoders"},
      {"velocity", "velocity estimate"}, {"current", "current noise and ADC"},
      {"delay", "one sample of delay"},  {"output", "DAC and amplifier"},
      {"realistic", "all (realistic)"},
  };
  return chains;
}

const std::vector<std::string>& AblationVariants() {
  static const std::vector<std::string> variants = {"AF_DSC", "AF_DSMC_DF"};
  return variants;
}

namespace {
// Each run of the tables also ideal, and the sine's ablation variants with every chain, with
// the gains in force (with tuned runs of the tables, their chain is one of those).
void AddComparisons(std::vector<Job>& jobs) {
  auto has = [&](const Job& job) {
    return std::any_of(jobs.begin(), jobs.end(), [&](const Job& j) {
      return j.scenario == job.scenario && j.variant == job.variant && j.sensors == job.sensors &&
             j.tuned == job.tuned;
    });
  };
  const std::vector<std::string>& ablated = AblationVariants();
  const std::size_t num_main = jobs.size();
  for (std::size_t k = 0; k < num_main; ++k) {
    std::vector<std::string> chains{"ideal"};
    if (jobs[k].tuned) chains.push_back(jobs[k].sensors);
    const std::string variant = VariantName(jobs[k].variant);
    if (jobs[k].scenario->name == "sine" && std::count(ablated.begin(), ablated.end(), variant)) {
      for (const auto& [chain, label] : AblationChains()) chains.push_back(chain);
    }
    for (const std::string& chain : chains) {
      const Job comparison{jobs[k].scenario, jobs[k].variant, chain, false};
      if (!has(comparison)) jobs.push_back(comparison);
    }
  }
}
}  // namespace

std::vector<Job> SelectJobs(const std::string& only, const std::string& sensors, bool tuned) {
  std::vector<Job> jobs;
  std::string scenario_name = only, variant_name;
  if (const auto comma = only.find(','); comma != std::string::npos) {
    scenario_name = only.substr(0, comma);
    variant_name = only.substr(comma + 1);
  }
  const Scenario* picked = scenario_name.empty() ? nullptr : &ScenarioByName(scenario_name);
  const bool one_variant = !variant_name.empty();
  const Variant chosen = one_variant ? ParseVariant(variant_name) : Variant::kAfDsc;
  for (const Scenario& s : AllScenarios()) {
    if (picked && picked != &s) continue;
    for (Variant v : AllVariants()) {
      if (!one_variant || v == chosen) jobs.push_back({&s, v, sensors, true, tuned});
    }
  }
  if (sensors != "ideal") AddComparisons(jobs);
  // Longest runs first, so the threads finish together.
  std::stable_sort(jobs.begin(), jobs.end(), [](const Job& a, const Job& b) {
    return a.scenario->duration_s > b.scenario->duration_s;
  });
  return jobs;
}

Runs::Runs(const std::vector<Job>& jobs, const std::vector<RunResult>& results) {
  for (std::size_t k = 0; k < jobs.size(); ++k)
    runs_[{jobs[k].sensors, jobs[k].tuned, jobs[k].scenario->name, VariantName(jobs[k].variant)}] =
        &results[k];
}

const RunResult* Runs::Find(const std::string& sensors, const std::string& scenario,
                            const std::string& variant, bool tuned) const {
  const auto found = runs_.find({sensors, tuned, scenario, variant});
  return found == runs_.end() ? nullptr : found->second;
}

}  // namespace blocksim
