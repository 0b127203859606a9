#include "apps/csv_table.hpp"

#include <fmt/core.h>

#include <charconv>
#include <cmath>
#include <fstream>

#include "sim/errors.hpp"

namespace chainscope::apps {

namespace {

// Splits one record into fields; a quoted field may hold commas, doubled quotes and line
// breaks, so the record may take several lines of `in`.
bool next_record(std::istream& in, std::vector<std::string>& fields) {
  fields.clear();
  std::string line;
  if (!std::getline(in, line)) return false;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0;; ++i) {
    if (i == line.size()) {
      if (!quoted) break;
      std::string more;  // a line break inside quotes
      if (!std::getline(in, more)) break;
      field.push_back('\n');
      line = std::move(more);
      i = static_cast<std::size_t>(-1);
      continue;
    }
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field.push_back('"');
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field.push_back(c);
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(std::move(field));
      field.clear();
    } else if (c != '\r') {
      field.push_back(c);
    }
  }
  fields.push_back(std::move(field));
  return true;
}

}  // namespace

CsvTable CsvTable::read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw sim::InputError(fmt::format("cannot read {}", path.string()));
  CsvTable t;
  t.path_ = path;
  if (!next_record(in, t.columns_)) throw sim::InputError(fmt::format("{} is empty; expected a header line", path.string()));
  std::vector<std::string> fields;
  while (next_record(in, fields)) {
    if (fields.size() == 1 && fields[0].empty()) continue;  // a blank line
    if (fields.size() > t.columns_.size())
      throw sim::InputError(fmt::format("{}, row {}: {} fields for {} columns", path.string(), t.rows_.size() + 1,
                                        fields.size(), t.columns_.size()));
    t.rows_.push_back(fields);
  }
  return t;
}

bool CsvTable::has(std::string_view column) const {
  for (const auto& c : columns_)
    if (c == column) return true;
  return false;
}

std::size_t CsvTable::index(std::string_view column) const {
  for (std::size_t k = 0; k < columns_.size(); ++k)
    if (columns_[k] == column) return k;
  throw sim::InputError(fmt::format("{} has no column {}", path_.string(), column));
}

const std::string& CsvTable::text(std::size_t row, std::string_view column) const {
  static const std::string empty;
  const std::size_t k = index(column);
  const auto& r = rows_.at(row);
  return k < r.size() ? r[k] : empty;
}

double CsvTable::number(std::size_t row, std::string_view column) const {
  const std::string& s = text(row, column);
  double v = std::nan("");
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size()) return std::nan("");
  return v;
}

}  // namespace chainscope::apps
