#pragma once
// V({1, 2, 3}): a Vector from a list, for the primitives' tests.
#include <initializer_list>

#include "framework/types.h"

namespace blocksim {

inline Vector V(std::initializer_list<double> values) {
  Vector v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

}  // namespace blocksim
