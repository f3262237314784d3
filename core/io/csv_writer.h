// A small time-series CSV writer: one header line of column names carrying their SI unit
// (e.g. "time_s", "pressure_drop_Pa", "bed_height_m"), then one row per call, flushed at once
// so a crash loses at most the row being written.
#pragma once
#include <cstdio>
#include <string>
#include <vector>

namespace bedlab {

class CsvWriter {
 public:
  // Creates (truncates) `path` and writes the header. Column names must be non-empty and free
  // of commas, quotes and line breaks. Throws InputError naming the path or the bad column.
  CsvWriter(const std::string& path, std::vector<std::string> columns);
  // Continue an existing file (resume): its header must equal `columns`; rows are appended.
  // Throws InputError naming the path if the file is missing or its header differs.
  struct Append {};
  CsvWriter(const std::string& path, std::vector<std::string> columns, Append);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  // One value per column, written in shortest round-trip form (reads back bitwise);
  // NaN/Inf are written as "nan"/"inf"/"-inf". Throws InputError on a count mismatch or I/O error.
  void row(const std::vector<double>& values);

  const std::vector<std::string>& columns() const { return columns_; }
  const std::string& path() const { return path_; }
  std::size_t rows() const { return rows_; }

 private:
  void put(const std::string& line);
  void check_columns() const;
  std::string header() const;
  std::string path_;
  std::vector<std::string> columns_;
  std::FILE* file_ = nullptr;
  std::size_t rows_ = 0;
};

}  // namespace bedlab
