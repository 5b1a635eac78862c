// libFuzzer target for the CSV reader behind CsvTrajectory and --reference files: any bytes must
// give a table or a std::invalid_argument naming the problem, never a crash, a hang or UB.
//   scripts/test.sh fuzz        (builds with clang, runs 60 s from the committed seeds)
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "blocks/primitives/csv_table.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const blocksim::CsvTable table = blocksim::ParseCsvTable("fuzz.csv", text);
    if (table.HasColumn("t")) table.CheckIncreasing(table.ColumnIndex("t"));
    for (const auto& column : table.columns) {
      if (column.size() != table.num_rows()) __builtin_trap();  // every column has every row
    }
  } catch (const std::invalid_argument&) {
    // a rejected file: the expected outcome for most inputs
  }
  return 0;
}
