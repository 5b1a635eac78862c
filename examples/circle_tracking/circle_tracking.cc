// circle tracking (CONTROL.md 3.2), one controller variant: circle_tracking --variant AF_DSMC_DF --out DIR
#include "examples/common/scenario_main.h"

int main(int argc, char** argv) {
  return blocksim::ScenarioMain(argc, argv, "circle", "circle tracking (CONTROL.md 3.2)");
}
