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

/// What every field visitor below shares: the path of the field being visited
/// ("controller.c1", "arm.links[0].length_m") and the walk into nested structs.
template <class Derived>
class FieldWalker {
 protected:
  std::string Path(const char* name) const { return prefix_ + name; }
  /// Visits a nested struct's fields, or those of each struct of a std::vector of them.
  template <class T>
  void Descend(const std::string& field, T& value) {
    if constexpr (requires {
                    value.size();
                    value[0].Serialize(static_cast<Derived*>(this));
                  }) {
      for (std::size_t i = 0; i < value.size(); ++i)
        Nested(field + "[" + std::to_string(i) + "].", value[i]);
    } else {
      Nested(field + ".", value);
    }
  }

 private:
  template <class S>
  void Nested(const std::string& prefix, S& s) {
    const std::string saved = prefix_;
    prefix_ = prefix;
    s.Serialize(static_cast<Derived*>(this));
    prefix_ = saved;
  }
  std::string prefix_;
};

/// Throws std::invalid_argument "<who>: <field> = v, must be <limits>" (per joint:
/// "<field>[j] = v", or "<field> has k entries, expected one per joint (n)") for the first field
/// outside its limits. `joints` < 0: Vector fields may have any length (not empty).
class FieldChecker : public FieldWalker<FieldChecker> {
 public:
  FieldChecker(std::string who, int joints) : who_(std::move(who)), joints_(joints) {}

  template <class T>
  void Visit(const char* name, T& value, const char* /*unit*/ = "", Limits limits = {}) {
    const std::string field = Path(name);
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
    } else {
      Descend(field, value);
    }
  }

  template <class E>
  void Visit(const char*, E&, const NameTable<E>&) {}  // an enum is always one of its names

 private:
  [[noreturn]] void Fail(const std::string& what, const Limits& limits) const {
    throw std::invalid_argument(who_ + ": " + what + ", must be " + limits.Describe());
  }

  std::string who_;
  int joints_;
};

/// Checks every field of `params` against its limits (FieldChecker). Serialize does not change
/// the struct: it only lists its fields.
template <class P>
void CheckFields(const P& params, const std::string& who, int joints) {
  FieldChecker checker(who, joints);
  const_cast<P&>(params).Serialize(&checker);
}

/// Sets one number field by its path, as files and messages name it: "controller.k1" (a per-joint
/// field: every entry), "controller.k1[1]" (one entry), "sensors.velocity_cutoff_hz". The value
/// must be within the field's limits (and whole for an integer field); anything else throws
/// std::invalid_argument naming the field, or listing the number fields there are.
class NumberSetter : public FieldWalker<NumberSetter> {
 public:
  NumberSetter(std::string path, double value) : path_(std::move(path)), value_(value) {}

  template <class T>
  void Visit(const char* name, T& field, const char* /*unit*/ = "", Limits limits = {}) {
    const std::string full = Path(name);
    if constexpr (std::is_same_v<T, double> || std::is_same_v<T, int> ||
                  std::is_same_v<T, std::uint64_t>) {
      names_ += (names_.empty() ? "" : ", ") + full;
      if (full != path_) return;
      Check(full, limits);
      if constexpr (!std::is_same_v<T, double>) {
        if (value_ != std::floor(value_))
          throw std::invalid_argument(full + " = " + FormatNumber(value_) +
                                      ", must be a whole number");
      }
      field = static_cast<T>(value_);
      found_ = true;
    } else if constexpr (std::is_same_v<T, Vector>) {
      names_ += (names_.empty() ? "" : ", ") + full;
      for (Eigen::Index j = -1; j < field.size(); ++j) {
        const std::string entry = j < 0 ? full : full + "[" + std::to_string(j) + "]";
        if (entry != path_) continue;
        Check(entry, limits);
        if (j < 0) {
          field.setConstant(value_);
        } else {
          field[j] = value_;
        }
        found_ = true;
      }
    } else if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, std::string>) {
      // Not a number.
    } else {
      Descend(full, field);
    }
  }
  template <class E>
  void Visit(const char*, E&, const NameTable<E>&) {}

  /// Throws unless the path named a field.
  void CheckFound() const {
    if (!found_)
      throw std::invalid_argument("no number field '" + path_ + "' (the fields: " + names_ +
                                  "; a per-joint one takes [j], from 0)");
  }

 private:
  void Check(const std::string& field, const Limits& limits) const {
    if (!limits.Admits(value_))
      throw std::invalid_argument(field + " = " + FormatNumber(value_) + ", must be " +
                                  limits.Describe());
  }

  std::string path_;
  double value_;
  std::string names_;
  bool found_ = false;
};

/// NumberSetter over `params`.
template <class P>
void SetNumberField(P& params, const std::string& path, double value) {
  NumberSetter setter(path, value);
  params.Serialize(&setter);
  setter.CheckFound();
}

/// One number field's value, read by its path (NumberSetter's, without an entry's [j]): a
/// double field as one entry and `scalar`.
struct NumberFieldValue {
  Vector value;
  bool scalar = false;
};

/// The walk GetNumberField makes.
class NumberGetter : public FieldWalker<NumberGetter> {
 public:
  explicit NumberGetter(std::string path) : path_(std::move(path)) {}

  template <class T>
  void Visit(const char* name, T& field, const char* /*unit*/ = "", Limits /*limits*/ = {}) {
    const std::string full = Path(name);
    if constexpr (std::is_same_v<T, double> || std::is_same_v<T, int> ||
                  std::is_same_v<T, std::uint64_t>) {
      if (full == path_)
        found_ = NumberFieldValue{Vector::Constant(1, static_cast<double>(field)), true};
    } else if constexpr (std::is_same_v<T, Vector>) {
      if (full == path_) found_ = NumberFieldValue{field, false};
    } else if constexpr (!std::is_same_v<T, bool> && !std::is_same_v<T, std::string>) {
      Descend(full, field);
    }
  }
  template <class E>
  void Visit(const char*, E&, const NameTable<E>&) {}

  const NumberFieldValue& found() const {
    if (found_.value.size() == 0) throw std::invalid_argument("no number field '" + path_ + "'");
    return found_;
  }

 private:
  std::string path_;
  NumberFieldValue found_;
};

/// The number field `path` of `params`; throws std::invalid_argument if there is none.
template <class P>
NumberFieldValue GetNumberField(const P& params, const std::string& path) {
  NumberGetter getter(path);
  const_cast<P&>(params).Serialize(&getter);  // Serialize only lists the fields
  return getter.found();
}

}  // namespace blocksim
