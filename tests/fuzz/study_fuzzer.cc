// libFuzzer target for the study file loader (robustness_study's YAML): any bytes must give a
// study or a std::invalid_argument naming the problem, never a crash, a hang or UB.
//   scripts/test.sh fuzz        (builds with clang, runs 60 s from studies/*.yaml)
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "diagrams/study.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const blocksim::Study study = blocksim::ParseStudy(text, "fuzz.yaml");
    if (study.samples_per_cell < 1 || study.scenarios.empty() || study.variants.empty() ||
        study.database.empty()) {
      __builtin_trap();  // a study that loads is a complete one
    }
    (void)study.Identity();
  } catch (const std::invalid_argument&) {
    // a rejected file: the expected outcome for most inputs
  }
  return 0;
}
