#pragma once
// The shared main of the single-scenario examples (sine_tracking, circle_tracking,
// disturbance_rejection): --variant NAME, --out DIR, --plant, --integrator, --reference FILE;
// prints the RMS error of each joint and writes the run's log as CSV. Bad input: one line on
// stderr, exit code 2; a diverged run: exit code 1.
#include <string>

namespace blocksim {
int ScenarioMain(int argc, char** argv, const std::string& scenario, const std::string& what);
}
