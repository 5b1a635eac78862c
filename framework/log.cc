#include "framework/log.h"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace blocksim {

int Log::ColumnIndex(const std::string& name) const {
  std::string names;
  for (int i = 0; i < width(); ++i) {
    if (column_names[i] == name) return i;
    names += (i ? ", " : "") + column_names[i];
  }
  throw std::invalid_argument("log has no column '" + name + "' (columns: " + names + ")");
}

void WriteCsv(const std::string& path, const std::vector<const Log*>& logs) {
  if (logs.empty()) throw std::invalid_argument("WriteCsv(" + path + "): no logs given");
  const Log& first = *logs.front();
  for (std::size_t i = 1; i < logs.size(); ++i) {
    if (logs[i]->times != first.times) {
      throw std::invalid_argument("WriteCsv(" + path + "): log " + std::to_string(i) + " (" +
                                  logs[i]->column_names.front() + ", ...) is sampled at other times "
                                  "than log 0; log them with the same period and offset");
    }
  }
  const std::string tmp = path + ".part";
  {
    std::ofstream out(tmp);
    if (!out) throw std::runtime_error("WriteCsv: cannot open '" + tmp + "' for writing");
    out << "t";
    for (const Log* log : logs)
      for (const auto& name : log->column_names) out << ',' << name;
    out << '\n';
    // Shortest round-trip form of each double: exact when read back, and fast to format.
    std::string row;
    char number[32];
    auto append = [&](double v) {
      const auto end = std::to_chars(number, number + sizeof number, v).ptr;
      row.append(number, end);
    };
    for (std::size_t k = 0; k < first.num_samples(); ++k) {
      row.clear();
      append(first.times[k]);
      for (const Log* log : logs) {
        for (int c = 0; c < log->width(); ++c) {
          row += ',';
          append(log->value(k, c));
        }
      }
      row += '\n';
      out << row;
    }
    if (!out) throw std::runtime_error("WriteCsv: writing '" + tmp + "' failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    throw std::runtime_error("WriteCsv: cannot move the log into '" + path + "': " + ec.message());
  }
}

}  // namespace blocksim
