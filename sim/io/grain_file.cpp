#include "sim/io/grain_file.hpp"

#include <fmt/core.h>

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>

#include "sim/model/errors.hpp"

namespace chainscope::sim {
namespace {

constexpr std::array<std::string_view, 6> kColumns{"x", "y", "r", "vx", "vy", "omega"};

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t begin = 0;
  while (true) {
    const auto comma = line.find(',', begin);
    fields.push_back(trim(line.substr(begin, comma == std::string_view::npos ? std::string_view::npos : comma - begin)));
    if (comma == std::string_view::npos) break;
    begin = comma + 1;
  }
  return fields;
}

std::optional<double> parse_double(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);  // from_chars rejects a leading '+'
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc{} || end != s.data() + s.size()) return std::nullopt;
  return v;
}

std::string columns_help() { return "x,y,r required; vx,vy,omega optional"; }

}  // namespace

std::vector<GrainInit> read_grain_file(const std::filesystem::path& path, std::vector<int>* lines) {
  const std::string file = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(fmt::format("grain file `{}` is a folder; give a CSV file", file));
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("grain file `{}`: cannot open it (does it exist?)", file));
  return read_grain_stream(in, file, lines);
}

std::vector<GrainInit> read_grain_stream(std::istream& in, const std::string& file, std::vector<int>* lines) {
  if (lines) lines->clear();

  // column_of[k] = index of kColumns[k] in the header, or -1 when absent.
  std::array<int, kColumns.size()> column_of;
  column_of.fill(-1);
  std::size_t n_columns = 0;
  bool have_header = false;
  std::vector<GrainInit> grains;
  std::string raw;
  for (int line_no = 1; std::getline(in, raw); ++line_no) {
    const std::string_view line = trim(raw);
    if (line.empty() || line.front() == '#') continue;
    const auto fields = split_commas(line);
    if (!have_header) {
      std::vector<std::string> unknown;
      for (std::size_t i = 0; i < fields.size(); ++i) {
        std::size_t k = 0;
        while (k < kColumns.size() && kColumns[k] != fields[i]) ++k;
        if (k == kColumns.size()) {
          unknown.push_back(fmt::format("`{}`", fields[i]));
        } else if (column_of[k] >= 0) {
          throw InputError(fmt::format("{}:{}: column `{}` appears twice in the header", file, line_no, fields[i]));
        } else {
          column_of[k] = static_cast<int>(i);
        }
      }
      if (!unknown.empty()) {
        const bool numeric = parse_double(fields[0]).has_value();
        std::string joined;
        for (const auto& u : unknown) joined += (joined.empty() ? "" : ", ") + u;
        throw InputError(fmt::format("{}:{}: {}: the first line must be a header naming the columns ({})",
                                     file, line_no,
                                     numeric ? "found numbers where the header was expected"
                                             : fmt::format("unknown column{} {}", unknown.size() > 1 ? "s" : "", joined),
                                     columns_help()));
      }
      for (std::size_t k = 0; k < 3; ++k)
        if (column_of[k] < 0)
          throw InputError(fmt::format("{}:{}: the header has no column `{}` ({})", file, line_no, kColumns[k],
                                       columns_help()));
      n_columns = fields.size();
      have_header = true;
      continue;
    }
    if (fields.size() != n_columns)
      throw InputError(fmt::format("{}:{}: {} value{} but the header has {} columns", file, line_no, fields.size(),
                                   fields.size() == 1 ? "" : "s", n_columns));
    std::array<double, kColumns.size()> v{0, 0, 0, 0, 0, 0};
    for (std::size_t k = 0; k < kColumns.size(); ++k) {
      if (column_of[k] < 0) continue;
      const auto field = fields[static_cast<std::size_t>(column_of[k])];
      const auto value = parse_double(field);
      if (!value || !std::isfinite(*value))
        throw InputError(fmt::format("{}:{}: column `{}` = `{}` is not a finite number", file, line_no, kColumns[k],
                                     field));
      v[k] = *value;
    }
    if (!(v[2] > 0))
      throw InputError(fmt::format("{}:{}: radius r = {} must be > 0 (m)", file, line_no, v[2]));
    grains.push_back(GrainInit{v[0], v[1], v[2], v[3], v[4], v[5]});
    if (lines) lines->push_back(line_no);
  }
  if (in.bad()) throw InputError(fmt::format("grain file `{}`: read error", file));
  if (!have_header)
    throw InputError(fmt::format("grain file `{}` is empty: expected a header line ({}) and one grain per line",
                                 file, columns_help()));
  if (grains.empty()) throw InputError(fmt::format("grain file `{}` has a header but no grains", file));
  return grains;
}

void write_grain_file(const std::filesystem::path& path, const std::vector<GrainInit>& grains) {
  std::FILE* out = std::fopen(path.string().c_str(), "w");
  if (!out) throw InputError(fmt::format("grain file `{}`: cannot open it for writing", path.string()));
  bool ok = std::fputs("x,y,r,vx,vy,omega\n", out) >= 0;
  for (const auto& g : grains) {
    // %.17g: enough digits for every double to read back bit-identical.
    ok = ok && std::fprintf(out, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", g.x, g.y, g.r, g.vx, g.vy, g.omega) > 0;
  }
  ok = (std::fclose(out) == 0) && ok;
  if (!ok) throw InputError(fmt::format("grain file `{}`: write failed (disk full?)", path.string()));
}

}  // namespace chainscope::sim
