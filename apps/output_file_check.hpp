// An output file must not be one of the command's inputs (writing it would destroy what the
// command reads), and must not be an existing file that is not a regular file (a device, a
// pipe, a folder). Checked before any work; InputError naming the option and the file.
#pragma once
#include <filesystem>
#include <span>
#include <string_view>

namespace chainscope::apps {

struct InputFile {
  std::filesystem::path path;
  std::string_view role;  // how messages name it, e.g. "the scene file", "grains.file"
};

void check_output_file(std::string_view option, const std::filesystem::path& output, std::span<const InputFile> inputs);

}  // namespace chainscope::apps
