#pragma once
// YAML reading and writing of parameter structs that list their fields (framework/fields.h).
//
//   YamlFile file("robot.yaml");                       // syntax errors: FILE:LINE
//   ControllerParams c = ControllerParams::Paper();
//   file.Read(file.root()["controller"], "controller", &c, /*joints=*/2);   // overlays the file
//   YAML::Emitter out; WriteFields(out, c);               // every field, units as comments
//
// A file gives only the fields it changes; the rest keep the values the struct had. An unknown
// key, a key written twice, a wrong type, a list of the wrong length or a value out of its
// limits throws std::invalid_argument "FILE:LINE: key 'controller.c1[1]': what is wrong".
// Numbers are written with the shortest text that reads back to the same double, so a file
// written by WriteFields reads back bit for bit.
//
// Not part of the installed package (it needs yaml-cpp): programs and the study link it.
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <map>
#include <string>
#include <system_error>
#include <type_traits>
#include <vector>

#include "framework/fields.h"

namespace blocksim {

/// A parsed YAML file (or text) and the messages that name its lines.
class YamlFile {
 public:
  /// Reads and parses `path`; a missing file or a syntax error throws naming it (and the line).
  explicit YamlFile(const std::string& path);
  /// Parses `text`; `source` names it in messages.
  static YamlFile FromText(const std::string& text, const std::string& source);

  const YAML::Node& root() const { return root_; }
  const std::string& source() const { return source_; }

  /// Throws std::invalid_argument "SOURCE:LINE: key 'KEY': what".
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& key,
                         const std::string& what) const;
  /// A map whose keys are all among `known`, each written once; else Fail naming the first
  /// offender (an unknown one with the valid keys).
  void CheckKeys(const YAML::Node& map, const std::string& where,
                 const std::vector<std::string>& known) const;
  /// A scalar of type T (`type` names it in the message: "an integer").
  template <class T>
  T Scalar(const YAML::Node& node, const std::string& key, const char* type) const {
    if (!node.IsScalar()) Fail(node, key, std::string("must be ") + type);
    if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
      // Decimal always: yaml-cpp reads 012 as octal (10) and 0x12 as hexadecimal.
      const std::string& text = node.Scalar();
      const char* first = text.data() + (text.size() > 1 && text[0] == '+' ? 1 : 0);
      const char* last = text.data() + text.size();
      T value{};
      const auto [end, error] = std::from_chars(first, last, value);
      if (error == std::errc::result_out_of_range)
        Fail(node, key, "'" + text + "' is out of the range of " + type);
      if (error != std::errc() || end != last) Fail(node, key, "'" + text + "' is not " + type);
      return value;
    } else {
      try {
        return node.as<T>();
      } catch (const YAML::Exception&) {
        Fail(node, key, "'" + node.Scalar() + "' is not " + type);
      }
    }
  }
  /// A finite number.
  double Number(const YAML::Node& node, const std::string& key) const;

  /// Overlays the fields of `params` that the map `node` gives (absent node: nothing changes).
  /// `key` is the map's path in messages ("" at the top); `joints` ≥ 0 checks every Vector's
  /// length.
  template <class P>
  void Read(const YAML::Node& node, const std::string& key, P* params, int joints) const;

 private:
  YamlFile(YAML::Node root, std::string source)
      : root_(std::move(root)), source_(std::move(source)) {}
  YAML::Node root_;
  std::string source_;
};

/// Collects the names of a struct's fields, in declaration order.
struct FieldNames {
  std::vector<std::string> names;
  template <class T, class... Rest>
  void Visit(const char* name, T&, const Rest&...) {
    names.push_back(name);
  }
};

template <class P>
std::vector<std::string> FieldNamesOf() {
  P p{};
  FieldNames collect;
  p.Serialize(&collect);
  return collect.names;
}

/// The archive that reads a YAML map into the fields of a struct.
class YamlFieldReader {
 public:
  YamlFieldReader(const YamlFile& file, const YAML::Node& map, std::string prefix, int joints)
      : file_(file), map_(map), prefix_(std::move(prefix)), joints_(joints) {}

  template <class T>
  void Visit(const char* name, T& value, const char* /*unit*/ = "", Limits limits = {}) {
    const YAML::Node node = map_[name];
    if (!node) return;
    ReadValue(node, prefix_ + name, value, limits);
  }

  template <class E>
  void Visit(const char* name, E& value, const NameTable<E>& table) {
    const YAML::Node node = map_[name];
    if (!node) return;
    const std::string key = prefix_ + name;
    const std::string text = file_.Scalar<std::string>(node, key, "a name");
    for (const auto& [v, n] : table) {
      if (text == n) {
        value = v;
        return;
      }
    }
    file_.Fail(node, key, "unknown name '" + text + "' (valid: " + JoinNames(table) + ")");
  }

 private:
  void CheckNumber(const YAML::Node& node, const std::string& key, double v,
                   const Limits& limits) const {
    if (!limits.Admits(v))
      file_.Fail(node, key, FormatNumber(v) + ", must be " + limits.Describe());
  }

  template <class T>
  void ReadValue(const YAML::Node& node, const std::string& key, T& value, const Limits& limits) {
    if constexpr (std::is_same_v<T, double>) {
      value = file_.Number(node, key);
      CheckNumber(node, key, value, limits);
    } else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, std::uint64_t>) {
      value = file_.Scalar<T>(node, key, std::is_same_v<T, int> ? "an integer" : "an integer >= 0");
      CheckNumber(node, key, static_cast<double>(value), limits);
    } else if constexpr (std::is_same_v<T, bool>) {
      value = file_.Scalar<bool>(node, key, "true or false");
    } else if constexpr (std::is_same_v<T, std::string>) {
      value = file_.Scalar<std::string>(node, key, "a text");
    } else if constexpr (std::is_same_v<T, Vector>) {
      if (!node.IsSequence()) file_.Fail(node, key, "must be a list, one number per joint");
      const auto size = static_cast<Eigen::Index>(node.size());
      if (joints_ >= 0 && size != joints_) {
        file_.Fail(node, key,
                   "has " + std::to_string(size) + " entries, expected one per joint (" +
                       std::to_string(joints_) + ")");
      }
      if (size == 0) file_.Fail(node, key, "is empty");
      Vector v(size);
      for (Eigen::Index j = 0; j < size; ++j) {
        const std::string entry = key + "[" + std::to_string(j) + "]";
        v[j] = file_.Number(node[j], entry);
        CheckNumber(node[j], entry, v[j], limits);
      }
      value = std::move(v);
    } else if constexpr (requires {
                           value.size();
                           value[0].Serialize(this);
                         }) {
      if (!node.IsSequence() || node.size() == 0) file_.Fail(node, key, "must be a non-empty list");
      T items(node.size());
      for (std::size_t i = 0; i < node.size(); ++i) {
        // An entry starts from the one it replaces (or the last there was).
        if (!value.empty()) items[i] = value[std::min(i, value.size() - 1)];
        file_.Read(node[i], key + "[" + std::to_string(i) + "]", &items[i], joints_);
      }
      value = std::move(items);
    } else {
      file_.Read(node, key, &value, joints_);
    }
  }

  const YamlFile& file_;
  const YAML::Node map_;  // const: a lookup of an absent key must not add it
  std::string prefix_;
  int joints_;
};

template <class P>
void YamlFile::Read(const YAML::Node& node, const std::string& key, P* params, int joints) const {
  if (!node) return;
  FieldNames names;
  params->Serialize(&names);
  CheckKeys(node, key, names.names);
  YamlFieldReader reader(*this, node, key.empty() ? "" : key + ".", joints);
  params->Serialize(&reader);
}

/// The archive that writes the fields of a struct as a YAML map, each number with its unit and
/// limits as a comment.
class YamlFieldWriter {
 public:
  explicit YamlFieldWriter(YAML::Emitter& out) : out_(out) {}

  template <class T>
  void Visit(const char* name, T& value, const char* unit = "", Limits limits = {}) {
    out_ << YAML::Key << name << YAML::Value;
    WriteValue(value);
    if constexpr (std::is_same_v<T, double> || std::is_same_v<T, int> ||
                  std::is_same_v<T, std::uint64_t> || std::is_same_v<T, Vector>) {
      std::string comment = *unit ? std::string("[") + unit + "]" : std::string();
      if (const std::string bounds = limits.Describe(); bounds != "finite")
        comment += (comment.empty() ? "" : " ") + bounds;
      if (!comment.empty()) out_ << YAML::Comment(comment);
    }
  }

  template <class E>
  void Visit(const char* name, E& value, const NameTable<E>& table) {
    out_ << YAML::Key << name << YAML::Value << NameOf(table, value)
         << YAML::Comment(JoinNames(table));
  }

 private:
  template <class T>
  void WriteValue(T& value) {
    if constexpr (std::is_same_v<T, double>) {
      out_ << FormatNumber(value);
    } else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, std::uint64_t> ||
                         std::is_same_v<T, bool> || std::is_same_v<T, std::string>) {
      out_ << value;
    } else if constexpr (std::is_same_v<T, Vector>) {
      out_ << YAML::Flow << YAML::BeginSeq;
      for (Eigen::Index j = 0; j < value.size(); ++j) out_ << FormatNumber(value[j]);
      out_ << YAML::EndSeq;
    } else if constexpr (requires {
                           value.size();
                           value[0].Serialize(this);
                         }) {
      out_ << YAML::BeginSeq;
      for (auto& item : value) WriteValue(item);
      out_ << YAML::EndSeq;
    } else {
      out_ << YAML::BeginMap;
      value.Serialize(this);
      out_ << YAML::EndMap;
    }
  }

  YAML::Emitter& out_;
};

/// Writes `params` as a YAML map (at the emitter's position: a top-level map, or a key's value).
template <class P>
void WriteFields(YAML::Emitter& out, const P& params) {
  YamlFieldWriter writer(out);
  out << YAML::BeginMap;
  const_cast<P&>(params).Serialize(&writer);
  out << YAML::EndMap;
}

/// `params` as YAML text.
template <class P>
std::string FieldsToYaml(const P& params) {
  YAML::Emitter out;
  WriteFields(out, params);
  return std::string(out.c_str()) + "\n";
}

}  // namespace blocksim
