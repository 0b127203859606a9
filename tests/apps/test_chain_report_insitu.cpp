// In-situ and offline chain reports are identical on a short demo run: the simulator runs
// 0.2 s of the built-in demo scene with the chain report subscribed next to the run writer;
// then `chainscope track-chains` reads the written file. Every file of chains/ (CSV and
// PNG) must match byte for byte.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include <fmt/core.h>

#include "apps/chains_report.hpp"
#include "common/run_chainscope.hpp"
#include "common/slurp.hpp"
#include "demo_scene.hpp"
#include "sim/io/run_writer.hpp"
#include "sim/scene/scene_loader.hpp"
#include "sim/simulation.hpp"

namespace chainscope {
namespace {

namespace fs = std::filesystem;

using test::slurp;

// Every file of insitu/chains/ (at least six) has a twin in offline/chains/ with the same
// bytes.
void expect_same_chain_reports(const fs::path& insitu, const fs::path& offline) {
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(insitu / "chains")) {
    ++files;
    const auto twin = offline / "chains" / e.path().filename();
    ASSERT_TRUE(fs::exists(twin)) << twin;
    EXPECT_TRUE(slurp(e.path()) == slurp(twin)) << e.path().filename() << " differs between in-situ and offline";
  }
  EXPECT_GE(files, 6u);
}

TEST(ChainsInSitu, DemoRunGivesTheSameReportInSituAndOffline) {
  const fs::path dir = fs::temp_directory_path() / ("chainscope_chains_insitu_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const sim::Scene scene = sim::load_scene_string(apps::kDemoSceneToml, "built-in demo scene", {},
                                                  {"run.duration=0.2", "run.frame_interval=0.005"});
  sim::Simulation simulation(scene, sim::scene_to_toml(scene), 0);
  simulation.prepare();
  apps::ChainReportOptions opt;
  opt.print_summary = false;
  std::size_t chains = 0, broken = 0;
  {
    sim::EventBus bus;
    sim::RunWriter writer(dir / "run.h5");
    apps::ChainReport report(opt, dir / "insitu");
    bus.subscribe(writer);
    bus.subscribe(report);
    simulation.run(bus);
    ASSERT_TRUE(report.totals().error.empty()) << report.totals().error;
    EXPECT_GE(report.totals().frames_tracked, 40u);
    chains = report.totals().chains;
    broken = report.totals().broken;
  }
  EXPECT_GT(chains, 0u) << "the demo run should form chains within 0.2 s";
  EXPECT_GT(broken, 0u) << "and break some";  // 10 chains, 5 broken when written
  const test::CliResult r =
      test::run_chainscope("track-chains '" + (dir / "run.h5").string() + "' -o '" + (dir / "offline").string() + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.both();
  ASSERT_NO_FATAL_FAILURE(expect_same_chain_reports(dir / "insitu", dir / "offline"));
  if (!HasFailure()) fs::remove_all(dir);
}


// The same through the command line: `simulate --analyze chains --report-dir A`, then
// `track-chains run.h5 -o B`; A/chains and B/chains must be the same bytes.
TEST(ChainsInSitu, SimulateAnalyzeChainsEqualsTrackChains) {
  const fs::path dir = fs::temp_directory_path() / ("chainscope_chains_cli_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "insitu");
  test::CliResult last;
  auto sh = [&](const std::string& args) {
    last = test::run_chainscope(args, dir);
    return last.exit_code;
  };
  ASSERT_EQ(sh("simulate --help"), 0);
  if (last.both().find("--analyze") == std::string::npos) GTEST_SKIP() << "simulate has no --analyze yet";
  const std::string run = fmt::format("'{}'", (dir / "run.h5").string());
  ASSERT_EQ(sh("simulate -o " + run + " --set run.duration=0.2 --set run.frame_interval=0.005 --analyze chains "
               "--report-dir '" + (dir / "insitu").string() + "'"),
            0)
      << last.both();
  EXPECT_NE(last.both().find("chains found"), std::string::npos) << last.both();
  ASSERT_EQ(sh("track-chains " + run + " -o '" + (dir / "offline").string() + "'"), 0) << last.both();
  ASSERT_NO_FATAL_FAILURE(expect_same_chain_reports(dir / "insitu", dir / "offline"));
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace chainscope
