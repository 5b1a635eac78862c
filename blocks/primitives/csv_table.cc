#include "blocks/primitives/csv_table.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace blocksim {

namespace {

std::string Trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::vector<std::string> SplitCells(std::string_view line) {
  std::vector<std::string> cells;
  std::string cell;
  for (const char c : line) {
    if (c == ',') {
      cells.push_back(Trim(cell));
      cell.clear();
    } else {
      cell += c;
    }
  }
  cells.push_back(Trim(cell));
  return cells;
}

// A cell as a message shows it: control bytes (a NUL would end the message) as \xNN.
std::string Printable(const std::string& cell) {
  std::string out;
  for (const unsigned char c : cell) {
    if (c >= 0x20 && c != 0x7F) {
      out += static_cast<char>(c);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      out += hex;
    }
  }
  return out;
}

std::string Where(const std::string& path, unsigned line) {
  return "'" + path + "' line " + std::to_string(line);
}

}  // namespace

int CsvTable::ColumnIndex(const std::string& name) const {
  for (std::size_t c = 0; c < header.size(); ++c)
    if (header[c] == name) return static_cast<int>(c);
  std::string names;
  for (const auto& h : header) names += (names.empty() ? "" : ", ") + h;
  throw std::invalid_argument("'" + path + "': no column '" + name + "' (columns: " + names + ")");
}

bool CsvTable::HasColumn(const std::string& name) const {
  for (const auto& h : header)
    if (h == name) return true;
  return false;
}

void CsvTable::CheckIncreasing(int c) const {
  for (std::size_t r = 1; r < num_rows(); ++r) {
    if (!(columns[c][r] > columns[c][r - 1])) {
      std::ostringstream msg;
      msg.precision(17);
      msg << Where(path, row_lines[r]) << ", column " << c + 1 << " ('" << header[c]
          << "'): " << columns[c][r] << " does not increase (previous " << columns[c][r - 1]
          << " on line " << row_lines[r - 1] << ")";
      throw std::invalid_argument(msg.str());
    }
  }
}

namespace {

// The whole text at once, line by line (reference files are small: reading them into memory
// first costs less than a streaming reader's buffer, and files and texts take one path).
void ParseLines(std::string_view text, CsvTable& table) {
  const std::string& path = table.path;
  unsigned line_no = 0;
  for (std::size_t begin = 0; begin < text.size();) {
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    const std::string_view line = text.substr(begin, end - begin);
    begin = end + 1;
    ++line_no;
    std::vector<std::string> cells = SplitCells(line);
    if (cells.size() == 1 && cells[0].empty()) continue;  // blank line
    if (table.header.empty()) {
      for (std::size_t c = 0; c < cells.size(); ++c) {
        if (cells[c].empty()) {
          throw std::invalid_argument(Where(path, line_no) + ", column " + std::to_string(c + 1) +
                                      ": empty column name in the header");
        }
        for (std::size_t d = 0; d < c; ++d) {
          if (cells[d] == cells[c]) {
            throw std::invalid_argument(Where(path, line_no) + ": column name '" + cells[c] +
                                        "' appears twice in the header");
          }
        }
      }
      table.header = cells;
      table.columns.resize(cells.size());
      continue;
    }
    if (cells.size() != table.header.size()) {
      throw std::invalid_argument(Where(path, line_no) + ": " + std::to_string(cells.size()) +
                                  " cells, but the header has " + std::to_string(table.header.size()));
    }
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::string& cell = cells[c];
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(cell.c_str(), &end);
      // (the whole cell: a NUL byte inside it is not the end of the number)
      if (cell.empty() || end != cell.c_str() + cell.size() || !std::isfinite(v)) {
        throw std::invalid_argument(Where(path, line_no) + ", column " + std::to_string(c + 1) + " ('" +
                                    table.header[c] + "'): '" + Printable(cell) + "' is not a finite number");
      }
      table.columns[c].push_back(v);
    }
    table.row_lines.push_back(line_no);
  }
  if (table.header.empty()) throw std::invalid_argument("'" + path + "': empty file (no header row)");
  if (table.num_rows() == 0) throw std::invalid_argument("'" + path + "': no data rows after the header");
}

}  // namespace

CsvTable ReadCsvTable(const std::string& path) {
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored))
    throw std::invalid_argument("cannot read CSV file '" + path + "': it is a directory");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  if (in) text << in.rdbuf();
  if (!in || in.bad()) {
    throw std::invalid_argument("cannot read CSV file '" + path + "': " + std::strerror(errno));
  }
  return ParseCsvTable(path, text.str());
}

CsvTable ParseCsvTable(const std::string& name, std::string_view text) {
  CsvTable table;
  table.path = name;
  ParseLines(text, table);
  return table;
}

}  // namespace blocksim
