// A text file written whole or not at all: the text goes to `<path>.part`, which is renamed
// to `<path>` once written and closed, so a reader never sees half a file and a failure
// leaves an existing `<path>` as it was.
#pragma once
#include <filesystem>
#include <string>
#include <string_view>

namespace chainscope::sim {

// False (and no `<path>.part` left behind) if the file could not be written.
bool write_whole_file(const std::filesystem::path& path, std::string_view text);
// The text of a file; empty if it cannot be read.
std::string read_whole_file(const std::filesystem::path& path);

}  // namespace chainscope::sim
