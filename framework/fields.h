#pragma once
// Parameters that declare their fields once (Drake's Serialize(Archive*) pattern). A parameter
// struct lists its fields as name–value pairs, each with its unit and bounds:
//
//   struct DcMotorParams {
//     Vector gear_ratio, inductance_h;
//     template <class Archive>
//     void Serialize(Archive* a) {
//       a->Visit("gear_ratio", gear_ratio, "-", Limits::Positive());
//       a->Visit("inductance_h", inductance_h, "H", Limits::Positive());
//     }
//   };
//
// and everything that needs the fields reads that one list: CheckFields below (validation with
// messages naming the field), framework/yaml_fields.h (reading and writing YAML, printing),
// python/src/fields_py.h (Python properties and keyword arguments).
//
// Field types: double, int, bool, std::uint64_t, std::string, Vector (one entry per joint),
// another struct with Serialize, a std::vector of such structs, and an enum with a NameTable.
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "framework/format.h"
#include "framework/types.h"

namespace blocksim {

/// The values a number may take: finite, and above `low` (strictly when `low_open`) and at most
/// `high`.
struct Limits {
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();
  bool low_open = false;

  static constexpr Limits Finite() { return {}; }
  static constexpr Limits Positive() { return {0, std::numeric_limits<double>::infinity(), true}; }
  static constexpr Limits NonNegative() { return {0, std::numeric_limits<double>::infinity()}; }
  static constexpr Limits Between(double low, double high) { return {low, high}; }

  bool Admits(double v) const {
    return std::isfinite(v) && (low_open ? v > low : v >= low) && v <= high;
  }
  /// "finite", "> 0", ">= 0", "in [1, 32]".
  std::string Describe() const {
    const bool bounded_below = std::isfinite(low), bounded_above = std::isfinite(high);
    if (bounded_below && bounded_above) {
      return std::string("in ") + (low_open ? "(" : "[") + FormatNumber(low) + ", " +
             FormatNumber(high) + "]";
    }
    if (bounded_below) return (low_open ? "> " : ">= ") + FormatNumber(low);
    if (bounded_above) return "<= " + FormatNumber(high);
    return "finite";
  }
};

/// The names of an enum's values, for files and messages: {{IntegrationScheme::kRk4, "rk4"}, …}.
template <class E>
using NameTable = std::vector<std::pair<E, const char*>>;

/// The name of `value` in `table` (its first entry if it is missing, which is a bug).
template <class E>
const char* NameOf(const NameTable<E>& table, E value) {
  for (const auto& [v, name] : table)
    if (v == value) return name;
  return table.front().second;
}

/// "a, b, c": the names of a table, for messages listing the valid ones.
template <class E>
std::string JoinNames(const NameTable<E>& table) {
  std::string s;
  for (const auto& entry : table) s += (s.empty() ? "" : ", ") + std::string(entry.second);
  return s;
}

/// The value named `name`; anything else throws std::invalid_argument "unknown <what> 'name'
/// (valid: …)".
template <class E>
E ParseName(const NameTable<E>& table, const std::string& name, const std::string& what) {
  for (const auto& [v, n] : table)
    if (name == n) return v;
  throw std::invalid_argument("unknown " + what + " '" + name + "' (valid: " + JoinNames(table) +
                              ")");
}

/// Throws std::invalid_argument "<who>: <field> = v, must be <limits>" (per joint:
/// "<field>[j] = v", or "<field> has k entries, expected one per joint (n)") for the first field
/// outside its limits. `joints` < 0: Vector fields may have any length (not empty).
class FieldChecker {
 public:
  FieldChecker(std::string who, int joints) : who_(std::move(who)), joints_(joints) {}

  template <class T>
  void Visit(const char* name, T& value, const char* /*unit*/ = "", Limits limits = {}) {
    const std::string field = prefix_ + name;
    if constexpr (std::is_same_v<T, double> || std::is_same_v<T, int> ||
                  std::is_same_v<T, std::uint64_t>) {
      if (!limits.Admits(static_cast<double>(value)))
        Fail(field + " = " + FormatNumber(static_cast<double>(value)), limits);
    } else if constexpr (std::is_same_v<T, Vector>) {
      if (joints_ >= 0 && value.size() != joints_) {
        throw std::invalid_argument(who_ + ": " + field + " has " + std::to_string(value.size()) +
                                    " entries, expected one per joint (" + std::to_string(joints_) +
                                    ")");
      }
      if (value.size() == 0) throw std::invalid_argument(who_ + ": " + field + " is empty");
      for (Eigen::Index j = 0; j < value.size(); ++j) {
        if (!limits.Admits(value[j]))
          Fail(field + "[" + std::to_string(j) + "] = " + FormatNumber(value[j]), limits);
      }
    } else if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, std::string>) {
      // Any value will do.
    } else if constexpr (requires {
                           value.size();
                           value[0].Serialize(this);
                         }) {
      for (std::size_t i = 0; i < value.size(); ++i)
        Nested(field + "[" + std::to_string(i) + "].", value[i]);
    } else {
      Nested(field + ".", value);
    }
  }

  template <class E>
  void Visit(const char*, E&, const NameTable<E>&) {}  // an enum is always one of its names

 private:
  template <class S>
  void Nested(const std::string& prefix, S& s) {
    const std::string saved = prefix_;
    prefix_ = prefix;
    s.Serialize(this);
    prefix_ = saved;
  }
  [[noreturn]] void Fail(const std::string& what, const Limits& limits) const {
    throw std::invalid_argument(who_ + ": " + what + ", must be " + limits.Describe());
  }

  std::string who_;
  int joints_;
  std::string prefix_;
};

/// Checks every field of `params` against its limits (FieldChecker). Serialize does not change
/// the struct: it only lists its fields.
template <class P>
void CheckFields(const P& params, const std::string& who, int joints) {
  FieldChecker checker(who, joints);
  const_cast<P&>(params).Serialize(&checker);
}

}  // namespace blocksim
