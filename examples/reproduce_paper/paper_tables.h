#pragma once
// The paper's measured RMS errors (Tables 3 and 4), as the reference our simulation is compared
// with. They are printed beside our numbers; nothing is tuned towards them. The tables we print
// have these rows, in this order.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace blocksim {

struct PaperRow {
  std::string scenario;
  std::string variant;
  Eigen::Vector2d rms_rad;
};

struct PaperTable {
  std::string title;
  std::vector<PaperRow> rows;  // the first is the reference of the % columns
};

/// Table 3 (sine; its second "AF_DSC" row is AF_DSMC, CONTROL.md 5) and Table 4 (circle, and
/// the disturbance rows).
inline const std::vector<PaperTable>& PaperTables() {
  static const std::vector<PaperTable> tables{
      {"Table 3: RMS tracking error, sine command",
       {{"sine", "AF_DSC", {1.83e-4, 2.95e-4}},
        {"sine", "AF_DSMC", {1.51e-4, 2.43e-4}},
        {"sine", "AF_DSMC_D", {1.05e-4, 1.69e-4}},
        {"sine", "AF_DSMC_DF", {0.75e-4, 1.06e-4}}}},
      {"Table 4: RMS tracking error, circle command",
       {{"circle", "AF_DSMC", {6.30e-4, 2.66e-4}},
        {"circle", "AF_DSMC_D", {2.84e-4, 1.26e-4}},
        {"circle", "AF_DSMC_DF", {1.04e-4, 0.80e-4}},
        {"circle_dist", "AF_DSC_DF", {3.66e-4, 1.31e-4}},
        {"circle_dist", "AF_DSMC_DF", {2.69e-4, 0.81e-4}}}},
  };
  return tables;
}

inline std::optional<Eigen::Vector2d> PaperRms(const std::string& scenario, const std::string& variant) {
  for (const PaperTable& table : PaperTables())
    for (const PaperRow& row : table.rows)
      if (row.scenario == scenario && row.variant == variant) return row.rms_rad;
  return std::nullopt;
}

}  // namespace blocksim
