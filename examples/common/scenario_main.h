#pragma once
// The shared main of the single-scenario examples (sine_tracking, circle_tracking,
// disturbance_rejection): --variant NAME, --out DIR, --plant, --integrator; prints the RMS
// error of each joint and writes the run's log as CSV.
#include <string>

namespace blocksim {
int ScenarioMain(int argc, char** argv, const std::string& scenario, const std::string& what);
}
