#pragma once
// The programs' figures and diagrams: gnuplot and Graphviz's dot, where installed (without
// them a program still writes its data, scripts and .dot files, and says what it could not
// draw).
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

namespace blocksim {

/// Whether `name` is a command on PATH.
bool HaveCommand(const std::string& name);

/// One gnuplot process for many figures, each drawn as soon as it is queued: starting gnuplot
/// (cairo, fonts) costs as much as drawing a figure. Draw may be called from several threads. A
/// figure is drawn when its PNG exists after Finish: gnuplot removes the PNG of a script that
/// fails, and goes on with the next. Without gnuplot nothing is drawn.
class GnuplotPipe {
 public:
  GnuplotPipe();
  GnuplotPipe(const GnuplotPipe&) = delete;
  GnuplotPipe& operator=(const GnuplotPipe&) = delete;
  ~GnuplotPipe() { Finish(); }

  /// Queues `script`, which writes `png`; an older `png` is removed first.
  void Draw(const std::filesystem::path& script, const std::filesystem::path& png);
  /// Waits until gnuplot has drawn everything queued.
  void Finish();

 private:
  std::mutex mutex_;
  FILE* pipe_ = nullptr;
};

/// Draws one figure and waits: whether `png` exists afterwards.
bool DrawFigure(const std::filesystem::path& script, const std::filesystem::path& png);

/// Lays out every `.dot` file as an SVG beside it (X.dot → X.svg), in one dot process; returns
/// the SVGs that could not be drawn (all of them without Graphviz).
std::vector<std::filesystem::path> DrawDiagrams(const std::vector<std::filesystem::path>& dots);

}  // namespace blocksim
