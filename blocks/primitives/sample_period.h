#pragma once
// The check every sampled primitive makes of its period.
#include <cmath>
#include <string>

#include "framework/format.h"

namespace blocksim {

/// "" if period_s is a usable sample period, else the complaint.
inline std::string SamplePeriodProblem(double period_s) {
  return period_s > 0 && std::isfinite(period_s)
             ? ""
             : "period_s = " + FormatNumber(period_s) + ", must be > 0";
}

}  // namespace blocksim
