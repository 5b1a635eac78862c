// sine tracking (CONTROL.md 3.1), one controller variant: sine_tracking --variant AF_DSMC_DF --out DIR
#include "examples/common/scenario_main.h"

int main(int argc, char** argv) {
  return blocksim::ScenarioMain(argc, argv, "sine", "sine tracking (CONTROL.md 3.1)");
}
