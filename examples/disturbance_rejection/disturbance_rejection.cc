// circle tracking with payload and voltage pulses (CONTROL.md 2.5), one controller variant: disturbance_rejection --variant AF_DSMC_DF --out DIR
#include "examples/common/scenario_main.h"

int main(int argc, char** argv) {
  return blocksim::ScenarioMain(argc, argv, "circle_dist", "circle tracking with payload and voltage pulses (CONTROL.md 2.5)");
}
