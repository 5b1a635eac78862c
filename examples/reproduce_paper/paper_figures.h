#pragma once
// reproduce_paper's figures (Figures 3–7 of the paper and the comparisons it adds): which runs
// and columns each plots, and the data and gnuplot script that draw it.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "blocks/actuators/elastoplastic_friction.h"
#include "examples/reproduce_paper/paper_runs.h"
#include "framework/log.h"

namespace blocksim {

/// A curve: the run (its Job::Name), the x and y columns of its report log, the label.
struct Curve {
  std::string run, x, y, label;
  double scale = 1;  // plots y / scale
};
struct Panel {
  std::string title, xlabel, ylabel;
  std::vector<Curve> curves;
  bool equal_axes = false;
};
/// A figure of panels, drawn once every run its curves read has finished.
struct Figure {
  std::string name, title;
  std::vector<Panel> panels;
  int columns;
  double clip = 0;  // > 0: the pre-roll is plotted, and |y| > clip is left out (a diverging run)

  std::filesystem::path Png(const std::filesystem::path& out) const;
  std::filesystem::path Script(const std::filesystem::path& out) const;
  /// The runs its curves read.
  std::vector<std::string> Runs() const;
};

/// The figures whose runs are all among `jobs`; the estimates figure scales the friction
/// estimates by `nominal_friction` (the controller's).
std::vector<Figure> PlanFigures(const std::vector<Job>& jobs,
                                const FrictionParams& nominal_friction);

/// The report logs of the runs, by run name ("sine_AF_DSC").
using RunLogs = std::map<std::string, const Log*>;

/// Writes the figure's data (figures/NAME.csv: exactly what it plots, t ≥ 0 unless it clips)
/// and its gnuplot script; returns the script's path.
std::filesystem::path WriteFigure(const std::filesystem::path& out, const RunLogs& logs,
                                  const Figure& figure);

}  // namespace blocksim
