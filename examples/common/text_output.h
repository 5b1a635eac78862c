#pragma once
// Numbers and files as the programs write them (tables, reports, CSV, scripts).
#include <filesystem>
#include <string>
#include <vector>

namespace blocksim {

/// "1.830e-04"; "" for a value that is not finite (the RMS of a run without samples is NaN).
std::string Sci(double v);
/// "45.2"; "" for a value that is not finite.
std::string OneDecimal(double v);
/// A CSV field: quoted, its quotes doubled, where it holds a comma, a quote or a line break.
std::string CsvField(const std::string& text);
/// Writes `text` to `path` through `path`.part and a rename, so that a failure leaves the old
/// file or none, never half of one. Throws std::runtime_error naming the file.
void WriteFileAtomically(const std::filesystem::path& path, const std::string& text);
/// Each of `warnings` as "warning: …" on stderr (a loader's RobotDescription::warnings).
void PrintWarnings(const std::vector<std::string>& warnings);

}  // namespace blocksim
