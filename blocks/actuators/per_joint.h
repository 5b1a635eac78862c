#pragma once
// Checks shared by the per-joint parameter structs of the actuator blocks.
#include <cmath>
#include <stdexcept>
#include <string>

#include "framework/format.h"
#include "framework/types.h"

namespace blocksim {

/// Throws std::invalid_argument "<who>: <field>[j] = v, must be <rule>" on the first entry of
/// `values` that fails `ok`, or when the size differs from `joints`.
template <class Ok>
void CheckPerJoint(const std::string& who, const char* field, const Vector& values, int joints,
                   Ok ok, const char* rule) {
  if (values.size() != joints) {
    throw std::invalid_argument(who + ": " + field + " has " + std::to_string(values.size()) +
                                " entries, expected one per joint (" + std::to_string(joints) + ")");
  }
  for (int j = 0; j < joints; ++j) {
    if (!std::isfinite(values[j]) || !ok(values[j])) {
      throw std::invalid_argument(who + ": " + field + "[" + std::to_string(j) +
                                  "] = " + FormatNumber(values[j]) + ", must be " + rule);
    }
  }
}

inline bool Positive(double v) { return v > 0; }
inline bool NonNegative(double v) { return v >= 0; }

}  // namespace blocksim
