// chainscope command line. Exceptions stop here and become exit codes:
// 0 ok, 1 bad input (InputError, CLI parse errors), 2 run-time failure.
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <cstdio>
#include <exception>

#include "apps/commands.hpp"
#include "sim/errors.hpp"

int main(int argc, char** argv) {
  CLI::App app{"chainscope: DEM of a granular monolayer pushed by an intruder, and its force-chain analyses"};
  app.require_subcommand(1);
  app.set_version_flag("--version", CHAINSCOPE_VERSION);
  chainscope::apps::add_simulate_command(app);
  chainscope::apps::add_scene_command(app);
  chainscope::apps::add_info_command(app);
  chainscope::apps::add_fabric_command(app);
  chainscope::apps::add_drag_command(app);
  chainscope::apps::add_render_command(app);
  chainscope::apps::add_track_chains_command(app);
  chainscope::apps::add_bench_command(app);
  chainscope::apps::add_report_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 1;
  } catch (const chainscope::sim::InputError& e) {
    fmt::print(stderr, "chainscope: error: {}\n", e.what());
    return 1;
  } catch (const chainscope::sim::RuntimeFailure& e) {
    fmt::print(stderr, "chainscope: run failed: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "chainscope: run failed: {}\n", e.what());
    return 2;
  }
  return 0;
}
