#include "io/csv_writer.h"

#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "common/errors.h"

namespace bedlab {

void CsvWriter::check_columns() const {
  if (columns_.empty()) throw InputError(path_, "a CSV file needs at least one column");
  for (const auto& c : columns_)
    if (c.empty() || c.find_first_of(",\"\r\n") != std::string::npos)
      throw InputError(path_, "bad CSV column name '" + c + "' (non-empty, no comma, quote or line break)");
}

std::string CsvWriter::header() const {
  std::string header;
  for (std::size_t i = 0; i < columns_.size(); ++i) header += (i ? "," : "") + columns_[i];
  return header;
}

CsvWriter::CsvWriter(const std::string& path, std::vector<std::string> columns)
    : path_(path), columns_(std::move(columns)) {
  check_columns();
  file_ = std::fopen(path_.c_str(), "w");
  if (!file_) throw InputError(path_, std::string("cannot create CSV file: ") + std::strerror(errno));
  put(header() + "\n");
}

CsvWriter::CsvWriter(const std::string& path, std::vector<std::string> columns, Append)
    : path_(path), columns_(std::move(columns)) {
  check_columns();
  std::FILE* in = std::fopen(path_.c_str(), "r");
  if (!in) throw InputError(path_, std::string("cannot open CSV file to continue it: ") + std::strerror(errno));
  std::string first;
  for (int c; (c = std::fgetc(in)) != EOF && c != '\n';) first += static_cast<char>(c);
  std::fclose(in);
  if (first != header())
    throw InputError(path_, "CSV header '" + first + "' differs from the columns to append ('" + header() + "')");
  file_ = std::fopen(path_.c_str(), "a");
  if (!file_) throw InputError(path_, std::string("cannot append to CSV file: ") + std::strerror(errno));
}

CsvWriter::~CsvWriter() {
  if (file_) std::fclose(file_);
}

void CsvWriter::row(const std::vector<double>& values) {
  if (values.size() != columns_.size())
    throw InputError(path_, "CSV row has " + std::to_string(values.size()) + " values, the header has " +
                                std::to_string(columns_.size()) + " columns");
  std::string line;
  char buf[64];
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) line += ',';
    double v = values[i];
    if (std::isnan(v)) {
      line += "nan";
    } else if (std::isinf(v)) {
      line += v > 0 ? "inf" : "-inf";
    } else {
      auto res = std::to_chars(buf, buf + sizeof buf, v);
      line.append(buf, res.ptr);
    }
  }
  put(line + "\n");
  ++rows_;
}

void CsvWriter::put(const std::string& line) {
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0)
    throw InputError(path_, std::string("cannot write CSV file: ") + std::strerror(errno));
}

}  // namespace bedlab
