#include "apps/run_file_needs.hpp"

#include <fmt/core.h>

#include "sim/model/errors.hpp"

namespace chainscope::apps {

namespace {

[[noreturn]] void fail_missing(const sim::RunReader& reader, std::string_view command, std::string_view key,
                               std::string_view what) {
  throw sim::InputError(fmt::format("{}: {} was written with {} = false, so it holds no {}; `{}` needs them "
                                    "(run the scene again with {} = true)",
                                    command, reader.path().string(), key, what, command, key));
}

}  // namespace

void require_positions(const sim::RunReader& reader, std::string_view command) {
  if (!reader.stored_output().frames) fail_missing(reader, command, "output.frames", "positions");
}

void require_contacts(const sim::RunReader& reader, std::string_view command) {
  if (!reader.stored_output().contacts) fail_missing(reader, command, "output.contacts", "contacts");
}

}  // namespace chainscope::apps
