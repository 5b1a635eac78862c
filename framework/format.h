#pragma once
// Numbers in messages with the digits they need to read back exactly ("1e-09", "0.28"), not
// std::to_string's six fixed decimals.
#include <charconv>
#include <string>

namespace blocksim {

inline std::string FormatNumber(double v) {
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
  return std::string(buf, end);
}

}  // namespace blocksim
