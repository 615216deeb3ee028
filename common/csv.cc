#include "common/csv.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace flam::common {
namespace {

std::string QuoteCell(const std::string& cell) {
  if (cell.find_first_of(",\"\n") == std::string::npos) return cell;
  std::string out = "\"";
  for (char c : cell) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::vector<std::string> SplitLine(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += c;
    }
  }
  cells.push_back(cell);
  return cells;
}

std::string HeaderLine(const std::vector<std::string>& columns) {
  std::string line;
  for (size_t i = 0; i < columns.size(); ++i) {
    if (i) line += ',';
    line += QuoteCell(columns[i]);
  }
  return line;
}

}  // namespace

CsvWriter::CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns,
                     bool append)
    : path_(path), columns_(std::move(columns)) {
  bool write_header = true;
  if (append && std::filesystem::exists(path) && std::filesystem::file_size(path) > 0) {
    std::ifstream in(path);
    std::string first;
    std::getline(in, first);
    if (first != HeaderLine(columns_)) {
      throw std::runtime_error("CSV file '" + path.string() + "' has header '" + first +
                               "', expected '" + HeaderLine(columns_) + "'");
    }
    write_header = false;
  }
  file_ = std::fopen(path.c_str(), append ? "a" : "w");
  if (!file_) throw std::runtime_error("cannot open CSV file '" + path.string() + "' for writing");
  if (write_header) {
    std::fprintf(file_, "%s\n", HeaderLine(columns_).c_str());
    Flush();
  }
}

CsvWriter::~CsvWriter() {
  if (file_) std::fclose(file_);
}

void CsvWriter::Row(const std::vector<double>& values) {
  if (values.size() != columns_.size()) {
    throw std::invalid_argument("CSV row has " + std::to_string(values.size()) + " values for " +
                                std::to_string(columns_.size()) + " columns");
  }
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) std::fputc(',', file_);
    if (std::isnan(values[i])) continue;  // empty cell: not measured in this row
    std::fprintf(file_, "%.10g", values[i]);
  }
  std::fputc('\n', file_);
  Flush();
}

void CsvWriter::RowText(const std::vector<std::string>& cells) {
  if (cells.size() != columns_.size()) {
    throw std::invalid_argument("CSV row has " + std::to_string(cells.size()) + " cells for " +
                                std::to_string(columns_.size()) + " columns");
  }
  std::fprintf(file_, "%s\n", HeaderLine(cells).c_str());
  Flush();
}

void CsvWriter::Flush() {
  if (std::fflush(file_) != 0 || std::ferror(file_)) {
    const int err = errno;
    std::clearerr(file_);
    throw std::runtime_error("cannot write to CSV file '" + path_.string() +
                             "': " + std::strerror(err));
  }
}

int CsvTable::Column(const std::string& name) const {
  for (size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return static_cast<int>(i);
  }
  return -1;
}

CsvTable ReadCsv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read CSV file '" + path.string() + "'");
  CsvTable table;
  std::string line;
  if (!std::getline(in, line)) return table;
  table.columns = SplitLine(line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto cells = SplitLine(line);
    std::vector<double> row(table.columns.size(), std::nan(""));
    for (size_t i = 0; i < cells.size() && i < row.size(); ++i) {
      char* end = nullptr;
      const double v = std::strtod(cells[i].c_str(), &end);
      if (!cells[i].empty() && end == cells[i].c_str() + cells[i].size()) row[i] = v;
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

}  // namespace flam::common
