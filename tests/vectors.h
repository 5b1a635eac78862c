#pragma once
// Vectors written inline in tests: V2(a, b) is the 2-vector (a, b).
#include "framework/types.h"

namespace blocksim {

inline Vector V2(double a, double b) { return (Vector(2) << a, b).finished(); }

}  // namespace blocksim
