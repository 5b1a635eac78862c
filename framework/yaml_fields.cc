#include "framework/yaml_fields.h"

#include <fstream>
#include <sstream>

namespace blocksim {

namespace {
YAML::Node Parse(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw std::invalid_argument(source + ":" + std::to_string(e.mark.line + 1) +
                                ": YAML syntax: " + e.msg);
  }
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot open '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}
}  // namespace

YamlFile::YamlFile(const std::string& path) : root_(Parse(ReadText(path), path)), source_(path) {}

YamlFile YamlFile::FromText(const std::string& text, const std::string& source) {
  return YamlFile(Parse(text, source), source);
}

void YamlFile::Fail(const YAML::Node& node, const std::string& key, const std::string& what) const {
  const int line = node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
  throw std::invalid_argument(source_ + (line > 0 ? ":" + std::to_string(line) : "") + ": key '" +
                              key + "': " + what);
}

void YamlFile::CheckKeys(const YAML::Node& map, const std::string& where,
                         const std::vector<std::string>& known) const {
  if (!map.IsMap()) Fail(map, where, "must be a map");
  std::map<std::string, int> lines;
  for (const auto& entry : map) {
    const std::string key = entry.first.Scalar();
    const std::string path = where.empty() ? key : where + "." + key;
    const int line = entry.first.Mark().line + 1;
    if (const auto [first, fresh] = lines.emplace(key, line); !fresh)
      Fail(entry.first, path,
           "written twice (first on line " + std::to_string(first->second) + ")");
    bool ok = false;
    for (const auto& k : known) ok = ok || k == key;
    if (ok) continue;
    std::string valid;
    for (const auto& k : known) valid += (valid.empty() ? "" : ", ") + k;
    Fail(entry.first, path, "unknown key (valid: " + valid + ")");
  }
}

double YamlFile::Number(const YAML::Node& node, const std::string& key) const {
  const double v = Scalar<double>(node, key, "a number");
  if (!std::isfinite(v)) Fail(node, key, "'" + node.Scalar() + "' is not finite");
  return v;
}

}  // namespace blocksim
