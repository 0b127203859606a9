// Reading back the CSV files the reports write (apps/report_csv.hpp): a header line, then
// rows; a field may be quoted as RFC 4180 says. For the commands that build on other
// commands' files (bench, report, sweep).
#pragma once
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace chainscope::apps {

class CsvTable {
 public:
  // Throws InputError naming the file if it cannot be read or a row has more fields than
  // the header.
  static CsvTable read(const std::filesystem::path& path);

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows() const { return rows_.size(); }
  bool has(std::string_view column) const;
  // The field as text; "" for a field the row lacks. InputError for an unknown column.
  const std::string& text(std::size_t row, std::string_view column) const;
  // The field as a number; NaN for "", "nan" or text that is not a number.
  double number(std::size_t row, std::string_view column) const;

 private:
  std::size_t index(std::string_view column) const;
  std::filesystem::path path_;
  std::vector<std::string> columns_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace chainscope::apps
