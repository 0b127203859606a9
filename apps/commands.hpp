// One function per subcommand, each defined in its own file apps/<name>_command.cpp.
// It adds the subcommand to the parser and sets the callback that runs it.
#pragma once
#include <CLI/CLI.hpp>

namespace chainscope::apps {

void add_simulate_command(CLI::App& app);
void add_scene_command(CLI::App& app);
void add_info_command(CLI::App& app);
void add_fabric_command(CLI::App& app);
void add_drag_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_track_chains_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_report_command(CLI::App& app);
void add_sweep_command(CLI::App& app);

}  // namespace chainscope::apps
