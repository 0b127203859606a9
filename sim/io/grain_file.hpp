// Grain file (grains.file; docs/scene.md, section 4): a CSV of grains given explicitly
// instead of a packing. Format: a header line naming the columns, then one grain per line.
// Columns x, y, r (m) are required; vx, vy (m/s) and omega (rad/s) are optional and default
// to 0. Any order; blank lines and lines starting with '#' are skipped. Unknown columns are
// an error (a typo such as "omgea" would otherwise silently drop data). Checking that the
// grains can start a run (inside the cell, not overlapping) is sim/start_state.hpp's job.
#pragma once
#include <filesystem>
#include <istream>
#include <string>
#include <vector>

namespace chainscope::sim {

struct GrainInit {
  double x, y, r;  // centre and radius, m
  double vx = 0, vy = 0;  // m/s
  double omega = 0;       // rad/s
};

// Reads a grain file; throws InputError naming the file and line on any problem
// (missing file, unknown/duplicate/missing column, wrong count, non-numeric, r <= 0, no grains).
// `lines`, when given, receives the line of each grain (for messages about a grain).
std::vector<GrainInit> read_grain_file(const std::filesystem::path& path, std::vector<int>* lines = nullptr);

// The same from a stream; `name` names the source in messages.
std::vector<GrainInit> read_grain_stream(std::istream& in, const std::string& name, std::vector<int>* lines = nullptr);

// Writes all six columns at full precision (%.17g), so reading back gives identical doubles.
// Throws InputError if the file cannot be written.
void write_grain_file(const std::filesystem::path& path, const std::vector<GrainInit>& grains);

}  // namespace chainscope::sim
