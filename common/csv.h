// Append-only CSV log: one header, one flushed line per row, so a crash loses at most the row being
// written.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace flam::common {

class CsvWriter {
 public:
  // Creates (or, with `append`, extends) the file. When appending to a file whose header differs
  // from `columns`, throws std::runtime_error. Throws if the file cannot be opened.
  CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns,
            bool append = false);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  // Writes one row; `values` must have one entry per column. Numbers are written with enough
  // digits to round-trip. Throws std::runtime_error naming the file when the row cannot be written
  // (a full disk).
  void Row(const std::vector<double>& values);
  // Writes one row of preformatted cells (quoted when they contain a comma or quote).
  void RowText(const std::vector<std::string>& cells);

  const std::vector<std::string>& columns() const { return columns_; }

 private:
  void Flush();  // throws when the stream failed

  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  std::vector<std::string> columns_;
};

// Reads a CSV written by CsvWriter (header + numeric rows). Non-numeric cells become NaN.
struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  // Index of `name` in columns, or -1.
  int Column(const std::string& name) const;
};
CsvTable ReadCsv(const std::filesystem::path& path);

}  // namespace flam::common
