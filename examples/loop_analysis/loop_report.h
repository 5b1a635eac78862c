#pragma once
// loop_analysis's presentation: the printed report, the CSV files and figures of one analysis,
// and the parameter sweep (a stability map).
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "diagrams/loop_analysis.h"

namespace blocksim {

/// The spectral radius, the `num_modes` least stable modes with their states, the margins per
/// joint and the MIMO disk margin.
void PrintAnalysis(const LoopAnalysis& a, const std::string& title, int num_modes,
                   std::ostream& out);

/// multipliers.csv, loop_bode.csv (|L| and phase per joint), loop_nyquist.csv, and the figures
/// bode.png and nyquist.png (gnuplot, where installed); says on `out` what it wrote.
void WriteLoopFigures(const LoopAnalysis& a, const std::string& title,
                      const std::filesystem::path& dir, std::ostream& out);

/// --sweep NAME=LOW:HIGH[:log]:N
struct Sweep {
  std::string name;
  double low = 0, high = 0;
  bool log = false;
  int count = 0;
  std::vector<double> Values() const;
};
/// Parses and checks a sweep: the field must be a number field of the options, and both ends
/// within its limits. Throws std::invalid_argument naming what is wrong.
Sweep ParseSweep(const std::string& text, const ExperimentOptions& options);

struct SweepPoint {
  double value = 0;
  std::string error;  // the run stopped before the analysis time (the loop was not analysed)
  double spectral_radius = 0;
  std::vector<LoopMargins> joints;
  DiskMargin mimo;
};
struct SweepResults {
  Sweep sweep;
  std::vector<SweepPoint> points;
};
/// Analyses the loop at every value, on every core.
SweepResults RunSweep(const Sweep& sweep, const Scenario& scenario, Variant variant,
                      const ExperimentOptions& options, const LoopAnalysisOptions& analysis);
/// Prints the table, writes sweep.csv and draws stability_map.png.
void WriteSweep(const SweepResults& results, const std::string& title,
                const std::filesystem::path& dir, std::ostream& out);

}  // namespace blocksim
