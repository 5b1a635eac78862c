#include "diagrams/loop_analysis.h"

#include <cmath>
#include <stdexcept>

#include "framework/format.h"

namespace blocksim {

void CheckAnalysisTime(const Scenario& scenario, const ExperimentOptions& options,
                       const LoopAnalysisOptions& analysis) {
  if (!std::isfinite(analysis.at_s) || analysis.at_s < -options.preroll_s)
    throw std::invalid_argument(
        "LoopAnalysisOptions.at_s = " + FormatNumber(analysis.at_s) +
        ", must be finite and >= the start, -preroll_s = " + FormatNumber(-options.preroll_s));
  if (analysis.at_s > scenario.duration_s)
    throw std::invalid_argument("LoopAnalysisOptions.at_s = " + FormatNumber(analysis.at_s) +
                                " s is past the end of the " + scenario.name + " run (" +
                                FormatNumber(scenario.duration_s) + " s)");
}

LoopAnalysis AnalyzeExperimentLoop(const Scenario& scenario, Variant variant,
                                   ExperimentOptions options, const LoopAnalysisOptions& analysis) {
  CheckAnalysisTime(scenario, options, analysis);
  LoopAnalysis a;
  a.at_s = analysis.at_s;
  options.record_logs = false;
  if (options.sensors.quantize &&
      (options.sensors.encoders || options.sensors.current_measurement ||
       options.sensors.output_stage)) {
    a.notes.push_back(
        "quantizers passed through (SensorOptions.quantize = false): a quantizer is flat between "
        "its levels and has no derivative; its error enters as a bounded noise of +-step/2");
  }
  options.sensors.quantize = false;
  const ExperimentDiagram e = BuildExperiment(scenario, variant, options);
  Simulator sim(*e.loop.diagram, StartContext(e.loop, ExperimentStart(e, options)),
                options.simulator);
  try {
    sim.AdvanceTo(analysis.at_s);
  } catch (const SimulationError& error) {
    throw std::runtime_error("the run to t = " + FormatNumber(analysis.at_s) +
                             " s, where the loop was to be linearized, stopped: " + error.what());
  }
  const Context& context = sim.get_context();
  // A run past the experiment's divergence bounds is analysed as nothing: say so instead.
  Vector qd(e.loop.num_joints), qd_dot(e.loop.num_joints);
  const std::string diverged = DivergenceAt(
      e.loop, context, {options.divergence_error_rad, options.divergence_speed_rad_s},
      VectorRef(qd.data(), qd.size()), VectorRef(qd_dot.data(), qd_dot.size()));
  if (!diverged.empty())
    throw std::runtime_error("the run to t = " + FormatNumber(analysis.at_s) +
                             " s, where the loop was to be linearized, stopped: " + diverged);
  PeriodicMapOptions map_options;
  map_options.differences = analysis.differences;
  map_options.simulator = options.simulator;
  const double period = options.controller.period_s;
  a.map = LinearizePeriodicMap(*e.loop.diagram, context, period, map_options);
  a.modes = Modes(a.map, analysis.min_share);
  a.stability = AssessStability(a.map);
  a.loop = BreakLoop(a.map, HeldStates(*e.loop.diagram, context, *e.loop.held_voltage));
  for (int j = 0; j < a.loop.num_channels(); ++j)
    a.joints.push_back(Margins(a.loop.Channel(j), analysis.margins));
  a.mimo = MimoDiskMargin(a.loop, analysis.margins);
  a.with_one_more_sample = AssessStability(a.loop.WithDelay(1).ClosedLoopMap().eigenvalues(), true);
  return a;
}

}  // namespace blocksim
