#pragma once
// The Python side of a parameter struct, from the one list of its fields (framework/fields.h):
//   BindFields(py::class_<DcMotorParams>(m, "DcMotorParams"));
// gives a property per field (vectors are copied in, and read as read-only arrays: assign a
// whole vector), `DcMotorParams(**fields)` starting from the C++ defaults (an unknown keyword is
// a TypeError listing the fields), a docstring listing each field with its unit and limits,
// and `to_yaml()` (framework/yaml_fields.h).
#include <algorithm>
#include <cctype>
#include <cstring>
#include <string>
#include <vector>

#include "framework/yaml_fields.h"
#include "python/src/bindings.h"

namespace blocksim::python {

/// The field of `s` named `name` (of type F).
template <class F>
struct FieldFinder {
  const char* name;
  F* found = nullptr;
  template <class T, class... Rest>
  void Visit(const char* n, T& value, const Rest&...) {
    if constexpr (std::is_same_v<T, F>) {
      if (found == nullptr && std::strcmp(n, name) == 0) found = &value;
    }
  }
};

template <class F, class S>
F& FieldOf(S& s, const char* name) {
  FieldFinder<F> finder{name};
  s.Serialize(&finder);
  return *finder.found;  // the property was made from the same list: always found
}

template <class S>
class FieldBinder {
 public:
  explicit FieldBinder(py::class_<S>& c) : c_(c) {}

  template <class T>
  void Visit(const char* name, T&, const char* unit = "", Limits limits = {}) {
    std::string help = name;
    if (*unit) help += std::string(" [") + unit + "]";
    if constexpr (std::is_arithmetic_v<T> || std::is_same_v<T, Vector>) {
      if (limits.Describe() != "finite") help += " " + limits.Describe();
    }
    Add<T>(name, help);
  }
  template <class E>
  void Visit(const char* name, E&, const NameTable<E>& table) {
    Add<E>(name, std::string(name) + ": one of " + JoinNames(table));
  }

  const std::vector<std::string>& names() const { return names_; }
  const std::string& doc() const { return doc_; }

 private:
  template <class T>
  void Add(const char* name, const std::string& help) {
    names_.push_back(name);
    doc_ += "\n  " + help;
    // As def_readwrite: the getter's reference keeps the struct alive; a nested struct is
    // changed in place (options.controller.c1 = ...).
    c_.def_property(
        name, [name](const S& s) -> const T& { return FieldOf<T>(const_cast<S&>(s), name); },
        [name](S& s, const T& value) { FieldOf<T>(s, name) = value; }, help.c_str());
  }

  py::class_<S>& c_;
  std::vector<std::string> names_;
  std::string doc_;
};

/// A Python enum from the C++ name table: "AF_DSMC_DF" → Variant.kAfDsmcDf, "rk45" → kRk45.
template <class E>
py::enum_<E> BindEnum(py::module_& m, const char* name, const NameTable<E>& table) {
  py::enum_<E> e(m, name);
  for (const auto& [value, text] : table) {
    std::string id = "k";
    bool word_start = true;
    for (const char* c = text; *c; ++c) {
      if (*c == '_') {
        word_start = true;
        continue;
      }
      id += word_start ? static_cast<char>(std::toupper(*c)) : static_cast<char>(std::tolower(*c));
      word_start = false;
    }
    e.value(id.c_str(), value);
  }
  // Before pybind11's own constructor, which takes any integer: ArmBackend(7) ran as something.
  e.def(py::init([name, &table](int value) {
          std::string valid;
          for (const auto& [entry, text] : table) {
            if (static_cast<int>(entry) == value) return entry;
            valid += (valid.empty() ? "" : ", ") + std::to_string(static_cast<int>(entry)) + " (" +
                     text + ")";
          }
          throw py::value_error(std::string(name) + "(" + std::to_string(value) +
                                "): not a value of " + name + "; valid: " + valid);
        }),
        py::arg("value"), py::prepend());
  return e;
}

template <class S>
py::class_<S> BindFields(py::class_<S> c) {
  S probe{};
  FieldBinder<S> binder(c);
  probe.Serialize(&binder);
  const std::vector<std::string> names = binder.names();
  std::string fields;
  for (const auto& n : names) fields += (fields.empty() ? "" : ", ") + n;
  const std::string type = py::str(c.attr("__name__"));
  c.def(py::init([names, fields, type](const py::kwargs& kwargs) {
          S s{};
          py::object self = py::cast(&s, py::return_value_policy::reference);
          for (const auto& [key, value] : kwargs) {
            const std::string k = py::str(key);
            if (std::find(names.begin(), names.end(), k) == names.end()) {
              throw py::type_error(type + ": unknown field '" + k + "' (fields: " + fields + ")");
            }
            self.attr(key) = value;
          }
          return s;
        }),
        (type + "(**fields): the C++ defaults, with the fields given changed." + binder.doc())
            .c_str());
  c.def(
      "to_yaml", [](const S& s) { return FieldsToYaml(s); },
      "The fields as YAML (the format of the programs' --params files).");
  return c;
}

}  // namespace blocksim::python
