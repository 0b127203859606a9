// What a command needs of a run file that its writer may have left out (scene keys
// output.frames and output.contacts, docs/run_file.md, "/frames"): an InputError naming the
// command, the file and the key when it is missing, before any output is written.
#pragma once
#include <string_view>

#include "sim/io/run_reader.hpp"

namespace chainscope::apps {

// The frames' positions and velocities (/frames/position ...).
void require_positions(const sim::RunReader& reader, std::string_view command);
// The frames' contacts (/contacts).
void require_contacts(const sim::RunReader& reader, std::string_view command);

}  // namespace chainscope::apps
