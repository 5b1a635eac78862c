#pragma once
// The paper's loop through the tools of framework/analysis: run the experiment to a time, take
// the map over one controller sample there, and read off its multipliers, its modes and the
// margins of each joint's loop broken at the held voltage.
#include <string>
#include <vector>

#include "diagrams/experiment.h"
#include "framework/analysis/linearize.h"
#include "framework/analysis/loop_margins.h"

namespace blocksim {

struct LoopAnalysisOptions {
  /// Where on the run the loop is linearized: the experiment runs from its start (the pre-roll at
  /// −preroll_s) to this time, and the map is taken over the sample that begins there.
  double at_s = 0;
  double min_share = 0.05;  // the states a mode lists: those with at least this share
  LinearizeOptions differences;
  MarginOptions margins;
};

struct LoopAnalysis {
  double at_s = 0;
  LinearModel map;          // over one controller sample: Φ, its states by name
  std::vector<Mode> modes;  // least stable first, the neutral ones last
  Stability stability;
  LoopTransfer loop;                // broken at the held voltage (ClosedLoop::held_voltage)
  std::vector<LoopMargins> joints;  // loop-at-a-time, joint j with the others closed
  DiskMargin mimo;                  // all joints at once
  /// This loop with one more sample of delay in every joint (LoopTransfer::WithDelay(1)): what
  /// the chain's computation delay does to it, from this linearization alone.
  Stability with_one_more_sample;
  std::vector<std::string> notes;  // what was changed to linearize (the quantizers)
};

/// Throws std::invalid_argument unless analysis.at_s is a time of the run: finite, from its start
/// (−preroll_s) to the scenario's end.
void CheckAnalysisTime(const Scenario& scenario, const ExperimentOptions& options,
                       const LoopAnalysisOptions& analysis);

/// Builds the experiment with these options (no loggers; quantizers passed through, said in
/// `notes`), runs it from ExperimentStart to at_s and analyses the loop there. A run that stops
/// before at_s throws std::runtime_error with the reason.
LoopAnalysis AnalyzeExperimentLoop(const Scenario& scenario, Variant variant,
                                   ExperimentOptions options,
                                   const LoopAnalysisOptions& analysis = {});

}  // namespace blocksim
