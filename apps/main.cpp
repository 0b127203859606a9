// chainscope command line. Exceptions stop here and become exit codes:
// 0 ok, 1 bad input (InputError, CLI parse errors), 2 run-time failure, 128 + the signal
// for a run stopped by SIGINT or SIGTERM (sim::Stopped).
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <csignal>
#include <cstdio>
#include <exception>
#include <string>
#include <utility>

#include "apps/commands.hpp"
#include "apps/work_queue.hpp"
#include "sim/model/errors.hpp"
#include "sim/io/hdf5_exit.hpp"
#ifdef CHAINSCOPE_WITH_MPI
#include "apps/mpi/mpi_work_queue.hpp"
#endif

int main(int argc, char** argv) {
  chainscope::sim::leave_hdf5_files_alone_at_exit();
  // Progress and summary lines reach a pipe or a log as they are printed.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  // Under a file size limit (ulimit -f) a write past it fails with EFBIG, and the run stops
  // cleanly like on a full disk (docs/run_file.md), instead of dying of SIGXFSZ.
  std::signal(SIGXFSZ, SIG_IGN);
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
  chainscope::apps::add_sweep_command(app);
#ifdef CHAINSCOPE_WITH_MPI
  // Started as a rank of a job: sweep and bench share their runs over MPI. MPI starts only
  // when one of them asks for the queue, never for the other commands.
  if (chainscope::apps::launched_by_mpi()) chainscope::apps::set_work_queue_factory(chainscope::apps::make_mpi_work_queue);
#endif
  // A first word that is no command gets its own message (CLI11 would say a subcommand is
  // required, as if none had been given).
  if (argc > 1 && argv[1][0] != '-') {
    std::string names;
    bool known = false;
    for (const CLI::App* sub : std::as_const(app).get_subcommands([](const CLI::App*) { return true; })) {
      names += (names.empty() ? "" : ", ") + sub->get_name();
      known = known || sub->check_name(argv[1]);
    }
    if (!known) {
      fmt::print(stderr, "chainscope: error: unknown command '{}'; the commands are {} (chainscope --help)\n", argv[1],
                 names);
      return 1;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 1;
  } catch (const chainscope::sim::InputError& e) {
    fmt::print(stderr, "chainscope: error: {}\n", e.what());
    return 1;
  } catch (const chainscope::sim::Stopped& e) {
    fmt::print(stderr, "chainscope: {}\n", e.what());
    return 128 + e.signal();
  } catch (const chainscope::sim::RuntimeFailure& e) {
    fmt::print(stderr, "chainscope: run failed: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "chainscope: run failed: {}\n", e.what());
    return 2;
  }
  return 0;
}
