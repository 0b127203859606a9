// CSV input for the reports' own tables (RFC 4180 as CsvWriter writes it: a header line,
// fields separated by commas, a quoted field may hold commas, doubled quotes and line breaks).
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace chainscope::sim {

using CsvRow = std::map<std::string, std::string>;

struct CsvTable {
  std::vector<std::string> columns;
  std::vector<CsvRow> rows;  // each row's fields by column name; a short row lacks the last ones
};

// Throws InputError naming the file when it cannot be read, has no header, or a quote is
// left open.
CsvTable read_csv_table(const std::filesystem::path& path);

// The field as a number: NaN when absent or empty; InputError naming the file, row and
// column when it is not a number.
double csv_number(const CsvRow& row, const std::string& column, const std::filesystem::path& path, std::size_t line);

}  // namespace chainscope::sim
