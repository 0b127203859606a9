#include "sim/io/csv_table.hpp"

#include <fmt/core.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "sim/model/errors.hpp"

namespace chainscope::sim {

namespace {

// Splits the text into records of fields; throws on an unterminated quote.
std::vector<std::vector<std::string>> records(const std::string& text, const std::filesystem::path& path) {
  std::vector<std::vector<std::string>> out;
  std::vector<std::string> record;
  std::string field;
  bool quoted = false, any = false;
  std::size_t line = 1;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    if (quoted) {
      if (c == '"' && k + 1 < text.size() && text[k + 1] == '"') {
        field.push_back('"');
        ++k;
      } else if (c == '"') {
        quoted = false;
      } else {
        if (c == '\n') ++line;
        field.push_back(c);
      }
      continue;
    }
    if (c == '"') {
      quoted = true;
      any = true;
    } else if (c == ',') {
      record.push_back(std::move(field));
      field.clear();
      any = true;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && k + 1 < text.size() && text[k + 1] == '\n') ++k;
      ++line;
      if (any || !field.empty()) {
        record.push_back(std::move(field));
        out.push_back(std::move(record));
      }
      record.clear();
      field.clear();
      any = false;
    } else {
      field.push_back(c);
      any = true;
    }
  }
  if (quoted) throw sim::InputError(fmt::format("{}:{}: a quoted field is not closed", path.string(), line));
  if (any || !field.empty()) {
    record.push_back(std::move(field));
    out.push_back(std::move(record));
  }
  return out;
}

}  // namespace

CsvTable read_csv_table(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw sim::InputError(fmt::format("cannot read the table {}", path.string()));
  std::ostringstream text;
  text << in.rdbuf();
  auto recs = records(text.str(), path);
  if (recs.empty()) throw sim::InputError(fmt::format("{}: empty, expected a header line", path.string()));
  CsvTable t;
  t.columns = std::move(recs.front());
  for (std::size_t r = 1; r < recs.size(); ++r) {
    CsvRow row;
    for (std::size_t c = 0; c < t.columns.size() && c < recs[r].size(); ++c) row[t.columns[c]] = std::move(recs[r][c]);
    t.rows.push_back(std::move(row));
  }
  return t;
}

double csv_number(const CsvRow& row, const std::string& column, const std::filesystem::path& path, std::size_t line) {
  const auto it = row.find(column);
  if (it == row.end() || it->second.empty()) return std::nan("");
  const char* begin = it->second.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (end == begin || *end != '\0')
    throw sim::InputError(fmt::format("{}: row {}, column {}: `{}` is not a number", path.string(), line, column, it->second));
  return v;
}

}  // namespace chainscope::sim
