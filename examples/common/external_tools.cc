#include "examples/common/external_tools.h"

#include <csignal>
#include <cstdlib>

namespace fs = std::filesystem;

namespace blocksim {

bool HaveCommand(const std::string& name) {
  return std::system(("command -v " + name + " >/dev/null 2>&1").c_str()) == 0;
}

GnuplotPipe::GnuplotPipe() {
  if (!HaveCommand("gnuplot")) return;
  std::signal(SIGPIPE, SIG_IGN);  // a gnuplot that dies makes writes fail, not the program
  pipe_ = popen("gnuplot 2>/dev/null", "w");
}

void GnuplotPipe::Draw(const fs::path& script, const fs::path& png) {
  std::lock_guard<std::mutex> lock(mutex_);
  fs::remove(png);
  if (pipe_ == nullptr) return;
  // Each script sets its own terminal and output; reset clears what a script leaves set, and
  // `unset multiplot` ends the multiplot of a script that failed inside it (else the next
  // script could not set its output).
  std::fprintf(pipe_,
               "reset errors\nload '%s'\nfailed = GPVAL_ERRNO\nunset multiplot\nunset output\n"
               "if (failed != 0) { system \"rm -f '%s'\" }\nreset\n",
               script.c_str(), png.c_str());
  std::fflush(pipe_);
}

void GnuplotPipe::Finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (pipe_ != nullptr) pclose(pipe_);
  pipe_ = nullptr;
}

bool DrawFigure(const fs::path& script, const fs::path& png) {
  GnuplotPipe gnuplot;
  gnuplot.Draw(script, png);
  gnuplot.Finish();
  return fs::exists(png);
}

std::vector<fs::path> DrawDiagrams(const std::vector<fs::path>& dots) {
  std::vector<fs::path> missing;
  auto svg_of = [](const fs::path& dot) { return fs::path(dot).replace_extension(".svg"); };
  for (const fs::path& dot : dots) fs::remove(svg_of(dot));
  // SVG: scalable, its text searchable, and half the time of a PNG (no rasterising). dot -O
  // writes X.dot.svg.
  if (HaveCommand("dot") && !dots.empty()) {
    std::string command = "dot -Tsvg -O";
    for (const fs::path& dot : dots) command += " '" + dot.string() + "'";
    (void)std::system((command + " 2>/dev/null").c_str());
    for (const fs::path& dot : dots) {
      std::error_code ignored;  // a diagram dot did not write is reported below
      fs::rename(dot.string() + ".svg", svg_of(dot), ignored);
    }
  }
  for (const fs::path& dot : dots)
    if (!fs::exists(svg_of(dot))) missing.push_back(svg_of(dot));
  return missing;
}

}  // namespace blocksim
