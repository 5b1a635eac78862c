#include "examples/common/text_output.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace blocksim {

namespace {
std::string Printf(const char* format, double v) {
  if (!std::isfinite(v)) return "";
  char text[32];
  std::snprintf(text, sizeof text, format, v);
  return text;
}
}  // namespace

std::string Sci(double v) { return Printf("%.3e", v); }
std::string OneDecimal(double v) { return Printf("%.1f", v); }

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

void WriteFileAtomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path part = path.string() + ".part";
  {
    std::ofstream out(part);
    out << text;
    out.close();
    if (!out) throw std::runtime_error("cannot write '" + part.string() + "'");
  }
  std::error_code error;
  std::filesystem::rename(part, path, error);
  if (error) {
    throw std::runtime_error("cannot rename '" + part.string() + "' to '" + path.string() +
                             "': " + error.message());
  }
}

void PrintWarnings(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
}

}  // namespace blocksim
