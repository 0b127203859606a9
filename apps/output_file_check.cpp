#include "apps/output_file_check.hpp"

#include <fmt/core.h>

#include <system_error>

#include "sim/model/errors.hpp"

namespace chainscope::apps {

void check_output_file(std::string_view option, const std::filesystem::path& output, std::span<const InputFile> inputs) {
  if (output.empty()) throw sim::InputError(fmt::format("{}: the file name is empty; give one", option));
  std::error_code ec;
  if (!std::filesystem::exists(output, ec)) return;  // a new file is nobody's input
  if (!std::filesystem::is_regular_file(output, ec))
    throw sim::InputError(fmt::format("{} {}: exists and is not a regular file, so it is not replaced; give another "
                                      "file name",
                                      option, output.string()));
  for (const InputFile& in : inputs)
    if (std::filesystem::equivalent(output, in.path, ec))
      throw sim::InputError(fmt::format("{} {}: is {} of this command, which writing it would destroy; give another "
                                        "file name",
                                        option, output.string(), in.role));
}

}  // namespace chainscope::apps
