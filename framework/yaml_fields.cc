#include "framework/yaml_fields.h"

#include <yaml-cpp/eventhandler.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace blocksim {

namespace {
// Where `text` stops being UTF-8 (a NUL byte counts: no text file has one), or npos.
std::size_t NotUtf8At(const std::string& text) {
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::size_t extra = 0;  // continuation bytes after a lead byte 110xxxxx, 1110xxxx, 11110xxx
    if (c == 0) return i;
    if (c >= 0x80) {
      if ((c >> 5) == 0x6)
        extra = 1;
      else if ((c >> 4) == 0xE)
        extra = 2;
      else if ((c >> 3) == 0x1E)
        extra = 3;
      else
        return i;
    }
    if (i + extra >= text.size() && extra > 0) return i;
    for (std::size_t k = 1; k <= extra; ++k)
      if ((static_cast<unsigned char>(text[i + k]) >> 6) != 0x2) return i;
    i += 1 + extra;
  }
  return std::string::npos;
}

// Listens to the parser only for where a document starts.
class DocumentStarts : public YAML::EventHandler {
 public:
  YAML::Mark start;
  void OnDocumentStart(const YAML::Mark& mark) override { start = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// Refuses a file with more than one document. Not YAML::LoadAll: yaml-cpp 0.7 (Debian 12)
// loops there for ever, growing, on text its parser stops at without consuming, such as a
// line that starts with a comma (yaml-cpp PR #1319); the fuzzer found it. The parser is asked
// for two documents at most.
void CheckOneDocument(const std::string& text, const std::string& source) {
  std::istringstream stream(text);
  YAML::Parser parser(stream);
  DocumentStarts starts;
  parser.HandleNextDocument(starts);
  if (!parser.HandleNextDocument(starts)) return;
  throw std::invalid_argument(source + ":" + std::to_string(starts.start.line + 1) +
                              ": the YAML document ends here, and a second document ('---') "
                              "or text that is not part of it follows: a file holds one");
}

YAML::Node Parse(const std::string& text, const std::string& source) {
  if (const std::size_t at = NotUtf8At(text); at != std::string::npos)
    throw std::invalid_argument(source + ": not a text file (not UTF-8 at byte " +
                                std::to_string(at) + "): a YAML file is UTF-8 text");
  YAML::Node document;
  try {
    CheckOneDocument(text, source);
    document = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw std::invalid_argument(source + ":" + std::to_string(e.mark.line + 1) +
                                ": YAML syntax: " + e.msg);
  }
  if (document.IsNull())
    throw std::invalid_argument(source + ": the file is empty (expected a YAML map of keys)");
  return document;
}

std::string ReadText(const std::string& path) {
  if (std::filesystem::is_directory(path))
    throw std::invalid_argument("cannot open '" + path + "': it is a folder, not a file");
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
