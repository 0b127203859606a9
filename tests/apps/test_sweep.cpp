// `chainscope sweep` (docs/sweep.md): the plan of a sweep file (the product of its lists,
// seeds, longest first, bad files refused), a tiny sweep in one process whose summary.csv
// is checked against the runs' own report files, rerun (finished runs skipped, a killed run
// run again), and the same sweep under `mpirun -n 3` giving the same summary to the byte.
#include <gtest/gtest.h>

#include <fmt/core.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include "sim/io/csv_table.hpp"
#include "apps/run_metrics.hpp"
#include "apps/sweep_plan.hpp"
#include "common/child_process.hpp"
#include "common/run_datasets.hpp"
#include "common/tool_test.hpp"
#include "sim/io/run_reader.hpp"
#include "sim/model/errors.hpp"

namespace {

using namespace chainscope::testing;
namespace apps = chainscope::apps;
namespace sim = chainscope::sim;

class Sweep : public ToolTest {
 protected:
  fs::path sweep_file(const std::string& text, const std::string& name = "sweep.toml") const {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  // The tiny scene, two speeds, two seeds: four runs of about a second.
  fs::path tiny_sweep() const {
    tiny_scene();
    return sweep_file("scene = \"tiny.toml\"\nseeds = 2\n[vary]\n\"intruder.speed\" = [0.01, 0.008]\n");
  }
};

double number(const sim::CsvRow& row, const std::string& column) { return sim::csv_number(row, column, "csv", 0); }

TEST_F(Sweep, PlanIsTheProductOfTheListsTimesTheSeedsLongestFirst) {
  tiny_scene();
  const fs::path f = sweep_file(
      "scene = \"tiny.toml\"\nseeds = 2\nfirst_seed = 5\n[set]\n\"run.frame_interval\" = 0.05\n"
      "[vary]\n\"cell.width\" = [0.06, 0.07]\n[vary.run]\nduration = [0.2, 0.4, 0.3]\n");
  const apps::SweepPlan p = apps::load_sweep(f);
  EXPECT_EQ(p.keys, (std::vector<std::string>{"cell.width", "run.duration"}));
  ASSERT_EQ(p.cases.size(), 6u);
  ASSERT_EQ(p.runs.size(), 12u);
  EXPECT_EQ(p.cases[0].name, "cell.width=0.06__run.duration=0.2");
  EXPECT_EQ(p.cases[5].name, "cell.width=0.07__run.duration=0.3");
  EXPECT_EQ(p.cases[1].overrides,
            (std::vector<std::string>{"run.frame_interval=0.05", "cell.width=0.06", "run.duration=0.4"}));
  EXPECT_EQ(p.runs[0].folder, fs::path("cell.width=0.06__run.duration=0.2") / "seed-5");
  EXPECT_EQ(p.runs[1].overrides.back(), "grains.seed=6");
  EXPECT_NE(p.runs[0].scene_toml.find("seed = 5"), std::string::npos);
  // Cost: grains x steps. The wider cell holds more grains, the longer run more steps.
  const std::vector<std::size_t> order = apps::longest_first(p);
  for (std::size_t k = 1; k < order.size(); ++k) EXPECT_GE(p.runs[order[k - 1]].cost, p.runs[order[k]].cost);
  EXPECT_EQ(p.runs[order[0]].folder.parent_path(), fs::path("cell.width=0.07__run.duration=0.4"));
  EXPECT_EQ(p.runs[order.back()].folder.parent_path(), fs::path("cell.width=0.06__run.duration=0.2"));
  // Seeds of a case cost the same (grain counts come from phi): plan order among them.
  EXPECT_LT(order[0], order[1]);
}

TEST_F(Sweep, BadFilesAreRefusedNamingTheKey) {
  tiny_scene();
  const struct {
    const char* text;
    const char* names;
  } cases[] = {
      {"scene = \"tiny.toml\"\nseed = 3\n", "`seed`"},
      {"scene = \"missing.toml\"\n", "missing.toml"},
      {"seeds = 0\n", "seeds = 0"},
      {"threads = 1.5\n", "threads"},
      {"[vary]\n\"intruder.speed\" = 0.01\n", "intruder.speed"},
      {"[vary]\n\"intruder.speed\" = []\n", "intruder.speed"},
      {"[vary]\n\"grains.seed\" = [1, 2]\n", "grains.seed"},
      {"[vary]\n\"intruder.speed\" = [0.01, -1.0]\n", "intruder.speed"},
      {"[vary]\n\"intruder.sped\" = [0.01]\n", "intruder.sped"},
      {"[set]\n\"run.duration\" = \"long\"\n", "run.duration"},
      {"[vary\n", "TOML syntax error"},
  };
  for (const auto& c : cases) {
    const fs::path f = sweep_file(c.text, "bad.toml");
    try {
      apps::load_sweep(f);
      ADD_FAILURE() << "no error for: " << c.text;
    } catch (const chainscope::sim::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.names), std::string::npos) << c.text << " -> " << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.toml"), std::string::npos) << e.what();
    }
  }
  // End to end: exit code 1, nothing created.
  sweep_file("[vary]\n\"intruder.speed\" = [0.01, -1.0]\n", "bad.toml");
  const CommandResult r = run(words({chainscope_binary(), "sweep bad.toml -o out"}));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(Sweep, SummaryIsTheEnsembleOfTheRunsAndARerunSkipsFinishedRuns) {
  tiny_sweep();
  const CommandResult first = run(words({chainscope_binary(), "sweep sweep.toml -o out"}));
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_NE(first.out.find("0 finished (skipped), 4 to run on 1 process"), std::string::npos) << first.out;
  const fs::path out = dir_ / "out";
  const auto summary = sim::read_csv_table(out / "summary.csv").rows;
  ASSERT_EQ(summary.size(), 2u);
  // Each case's mean and standard error, by hand from the runs' own report files.
  for (const auto& row : summary) {
    SCOPED_TRACE(row.at("case"));
    EXPECT_EQ(row.at("seeds"), "2");
    std::vector<double> drag, z, breaks;
    for (const char* seed : {"seed-1", "seed-2"}) {
      const fs::path run_dir = out / row.at("case") / seed;
      drag.push_back(number(sim::read_csv_table(run_dir / "drag" / "drag_summary.csv").rows.at(0), "mean"));
      for (const auto& f : sim::read_csv_table(run_dir / "fabric" / "fabric_summary.csv").rows)
        if (f.at("network") == "all" && f.at("region") == "roi") z.push_back(number(f, "z_mean"));
      double b = 0;
      for (const auto& c : sim::read_csv_table(run_dir / "chains" / "chains.csv").rows) b += c.at("broken_time").empty() ? 0 : 1;
      breaks.push_back(b);
    }
    ASSERT_EQ(z.size(), 2u);
    // Two samples: mean (a + b) / 2, standard error |a - b| / 2.
    EXPECT_DOUBLE_EQ(number(row, "drag_mean"), 0.5 * (drag[0] + drag[1]));
    EXPECT_NEAR(number(row, "drag_stderr"), 0.5 * std::fabs(drag[0] - drag[1]), 1e-15);
    EXPECT_DOUBLE_EQ(number(row, "z_all_mean"), 0.5 * (z[0] + z[1]));
    EXPECT_NEAR(number(row, "z_all_stderr"), 0.5 * std::fabs(z[0] - z[1]), 1e-15);
    EXPECT_DOUBLE_EQ(number(row, "breaks_mean"), 0.5 * (breaks[0] + breaks[1]));
    EXPECT_GT(number(row, "breaks_mean"), 0.0);
    for (const char* c : {"z_bearing_mean", "rho_dissipative_mean", "length_over_dg_mean", "cavity_area_mean"})
      EXPECT_TRUE(std::isfinite(number(row, c))) << c;
  }
  EXPECT_EQ(summary[0].at("intruder.speed"), "0.01");
  EXPECT_EQ(summary[1].at("intruder.speed"), "0.008");
  const std::string before = slurp(out / "summary.csv");

  // Run again: everything is finished.
  const CommandResult again = run(words({chainscope_binary(), "sweep sweep.toml -o out"}));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("4 finished (skipped), 0 to run"), std::string::npos) << again.out;
  EXPECT_EQ(slurp(out / "summary.csv"), before);

  // A run killed half-way: no metrics.csv, a .part file and partial reports. It runs again
  // from scratch and gives the same numbers (the simulation is deterministic).
  const fs::path killed = out / "intruder.speed=0.008" / "seed-2";
  fs::remove(killed / "metrics.csv");
  fs::remove(killed / "run.h5");
  std::ofstream(killed / "run.h5.part") << "a killed run's file";
  const CommandResult resumed = run(words({chainscope_binary(), "sweep sweep.toml -o out"}));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("3 finished (skipped), 1 to run"), std::string::npos) << resumed.out;
  EXPECT_TRUE(fs::exists(killed / "run.h5"));
  EXPECT_FALSE(fs::exists(killed / "run.h5.part"));
  EXPECT_EQ(slurp(out / "summary.csv"), before);

  // The base scene changed under finished runs: refused, naming a run folder, exit 1.
  std::ofstream(dir_ / "tiny.toml", std::ios::app) << "[contacts.grain_grain]\nfriction = 1.0\n";
  const CommandResult stale = run(words({chainscope_binary(), "sweep sweep.toml -o out"}));
  EXPECT_EQ(stale.exit_code, 1);
  EXPECT_NE(stale.err.find("another scene"), std::string::npos) << stale.err;
  EXPECT_EQ(slurp(out / "summary.csv"), before);
}

// A run that stops with an error leaves failed.txt; the summary counts it in its case's
// `failed` and not in `seeds`, the sweep ends with exit code 2, and running it again tries
// the failed runs again (and counts them once).
TEST_F(Sweep, AFailedRunIsCountedInItsCaseAndTheSweepEndsWithExitCode2) {
  tiny_scene();
  // run.max_overlap = 0.001: the first grain the intruder meets overloads within 100 steps.
  sweep_file("scene = \"tiny.toml\"\nseeds = 2\n[vary]\n\"run.max_overlap\" = [0.2, 0.001]\n");
  for (int attempt = 0; attempt < 2; ++attempt) {
    SCOPED_TRACE(attempt);
    const CommandResult r = run(words({chainscope_binary(), "sweep sweep.toml -o out"}));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("2 of "), std::string::npos) << r.err;
    const auto summary = sim::read_csv_table(dir_ / "out" / "summary.csv").rows;
    ASSERT_EQ(summary.size(), 2u);
    EXPECT_EQ(summary[0].at("run.max_overlap"), "0.2");
    EXPECT_EQ(summary[0].at("seeds"), "2");
    EXPECT_EQ(summary[0].at("failed"), "0");
    EXPECT_TRUE(std::isfinite(number(summary[0], "drag_mean")));
    EXPECT_EQ(summary[1].at("run.max_overlap"), "0.001");
    EXPECT_EQ(summary[1].at("seeds"), "0");
    EXPECT_EQ(summary[1].at("failed"), "2");
    EXPECT_EQ(summary[1].at("drag_mean"), "nan");
    for (const char* seed : {"seed-1", "seed-2"}) {
      const fs::path failed = dir_ / "out" / "run.max_overlap=0.001" / seed / "failed.txt";
      ASSERT_TRUE(fs::exists(failed)) << failed;
      EXPECT_NE(slurp(failed).find("run.max_overlap"), std::string::npos);
    }
  }
}

// A run killed after a checkpoint is resumed by the next attempt (docs/run_file.md,
// section 6): its run file equals an uninterrupted run's dataset for dataset, its reports
// (made again from the finished file) and its metrics are the same.
TEST_F(Sweep, AKilledRunIsResumedFromItsCheckpointToTheSameResults) {
  std::ofstream(tiny_scene(), std::ios::app) << "[output]\ncheckpoint_interval = 0.0\n";
  sweep_file("scene = \"tiny.toml\"\nseeds = 1\n[vary]\n\"intruder.speed\" = [0.01]\n");
  ASSERT_EQ(run(words({chainscope_binary(), "sweep sweep.toml -o whole"})).exit_code, 0);
  const fs::path run_dir = fs::path("intruder.speed=0.01") / "seed-1";
  {
    ChildProcess child({"sweep", (dir_ / "sweep.toml").string(), "-o", (dir_ / "cut").string()}, dir_ / "err.txt");
    std::size_t frames = 0;
    for (int tries = 0; tries < 6000 && frames < 8 && child.running(); ++tries) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      try {
        frames = chainscope::sim::RunReader(dir_ / "cut" / run_dir / "run.h5.part").frame_count();
      } catch (const chainscope::sim::InputError&) {
      }
    }
    ::kill(child.pid(), SIGKILL);
    ASSERT_TRUE(WIFSIGNALED(child.wait())) << "the sweep ended before it was killed";
  }
  ASSERT_TRUE(fs::exists(dir_ / "cut" / run_dir / "run.h5.state"));
  const CommandResult again = run(words({chainscope_binary(), "sweep sweep.toml -o cut"}));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("resumed from its checkpoint"), std::string::npos) << again.out;
  expect_same_datasets(dir_ / "whole" / run_dir / "run.h5", dir_ / "cut" / run_dir / "run.h5");
  for (const char* report : {"drag/drag_summary.csv", "drag/drag.csv", "fabric/fabric_summary.csv", "chains/chains.csv"})
    EXPECT_EQ(slurp(dir_ / "whole" / run_dir / report), slurp(dir_ / "cut" / run_dir / report)) << report;
  EXPECT_EQ(slurp(dir_ / "whole" / "summary.csv"), slurp(dir_ / "cut" / "summary.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "cut" / run_dir / "run.h5.state"));
}

// Each run is warned about as `simulate` warns (docs/cli.md, section 2): here a time step of
// half the Rayleigh time.
TEST_F(Sweep, ARunIsWarnedAboutAsSimulateWarns) {
  tiny_scene();
  sweep_file("scene = \"tiny.toml\"\nseeds = 1\n[vary]\n\"run.dt\" = [1e-4]\n");
  const CommandResult r = run(words({chainscope_binary(), "sweep sweep.toml -o out"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("chainscope: warning: the time step 0.0001 s is 0.5 of the smallest Rayleigh time"),
            std::string::npos)
      << r.err;
}

// A bench ensemble killed part way is taken up by the same command with the same
// --work-dir: finished runs kept, killed ones resumed from their checkpoints; the summary is
// the uninterrupted one's, byte for byte. A folder of another bench is refused.
TEST_F(Sweep, AKilledBenchEnsembleIsTakenUpWhereItEnded) {
  tiny_scene();
  // A checkpoint every 20 ms of wall time (the reference runs record every step, so a
  // checkpoint after every block would be one a step).
  const std::string args = "bench --scene tiny.toml --seeds 2 --set run.duration=0.1 "
                           "--set output.checkpoint_interval=0.02 --machine t";
  const CommandResult whole = run(words({chainscope_binary(), args, "-o whole/t.csv --work-dir w1"}));
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  {
    std::vector<std::string> argv{"bench", "--scene", (dir_ / "tiny.toml").string(), "--seeds", "2", "--set",
                                  "run.duration=0.1", "--set", "output.checkpoint_interval=0.02", "--machine", "t",
                                  "-o", (dir_ / "cut" / "t.csv").string(), "--work-dir", (dir_ / "w2").string()};
    ChildProcess child(argv, dir_ / "err.txt");
    bool finished_one = false;
    for (int tries = 0; tries < 6000 && !finished_one && child.running(); ++tries) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      for (const char* r : {"run00", "run01", "run02", "run03"})
        finished_one = finished_one || fs::exists(dir_ / "w2" / r / "measured.txt");
    }
    ::kill(child.pid(), SIGKILL);
    ASSERT_TRUE(WIFSIGNALED(child.wait())) << "the bench ended before it was killed";
  }
  ASSERT_TRUE(fs::exists(dir_ / "w2" / "bench_plan.txt"));
  const CommandResult again = run(words({chainscope_binary(), args, "-o cut/t.csv --work-dir w2"}));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("an earlier attempt's"), std::string::npos) << again.out;
  EXPECT_EQ(slurp(dir_ / "cut" / "t-summary.csv"), slurp(dir_ / "whole" / "t-summary.csv"));

  fs::create_directories(dir_ / "w3");
  std::ofstream(dir_ / "w3" / "bench_plan.txt") << "another bench\n";
  const CommandResult other = run(words({chainscope_binary(), args, "-o other/t.csv --work-dir w3"}));
  EXPECT_EQ(other.exit_code, 1);
  EXPECT_NE(other.err.find("holds the runs of another bench"), std::string::npos) << other.err;
}

// `--finished` summarises what a stopped ensemble has measured, without running anything: the
// runs that finished, each with its baseline. Here seed 2's variant is taken as not finished,
// then seed 1's baseline: the table keeps the runs that have their baseline, and the
// summary pairs only those, with the values of the whole ensemble's table.
TEST_F(Sweep, AStoppedBenchEnsembleIsSummarisedFromTheRunsThatFinished) {
  tiny_scene();
  const std::string args = "bench --scene tiny.toml --seeds 2 --set run.duration=0.05 --machine t";
  const CommandResult whole = run(words({chainscope_binary(), args, "-o whole/t.csv --work-dir w --keep"}));
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  const auto table = [&](const fs::path& f) { return sim::read_csv_table(dir_ / f).rows; };
  const auto all = table("whole/t.csv");
  ASSERT_EQ(all.size(), 4u);
  // The plan's runs: run00, run01 of seed 1 (baseline first), run02, run03 of seed 2.
  const auto row_named = [&](const std::vector<sim::CsvRow>& rows, const std::string& name) {
    for (const auto& r : rows)
      if (r.at("variant") == name) return r;
    ADD_FAILURE() << "no row " << name;
    return sim::CsvRow{};
  };
  std::vector<std::string> baselines, variants;
  for (const auto& r : all) (r.at("kind") == r.at("baseline") ? baselines : variants).push_back(r.at("variant"));
  ASSERT_EQ(baselines.size(), 2u);
  ASSERT_EQ(variants.size(), 2u);
  fs::remove(dir_ / "w" / "run03" / "measured.txt");
  const CommandResult part = run(words({chainscope_binary(), args, "-o part/t.csv --work-dir w --finished"}));
  ASSERT_EQ(part.exit_code, 0) << part.err;
  EXPECT_NE(part.out.find("3 of 4 runs finished"), std::string::npos) << part.out;
  const auto rows = table("part/t.csv");
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& r : rows)
    for (const char* c : {"drag_mean", "z_mean", "rho_mean", "drag_error"})
      EXPECT_EQ(r.at(c), row_named(all, r.at("variant")).at(c)) << r.at("variant") << " " << c;
  for (const auto& r : table("part/t-summary.csv")) EXPECT_EQ(r.at("pairs"), "1") << r.at("observable");
  EXPECT_TRUE(fs::exists(dir_ / "w" / "run02" / "measured.txt"));  // the folder is left as it was
  const std::string table_before = slurp(dir_ / "part" / "t.csv");
  const CommandResult again = run(words({chainscope_binary(), args, "-o part/t.csv --work-dir w --finished"}));
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_NE(again.err.find("exists"), std::string::npos) << again.err;
  EXPECT_EQ(slurp(dir_ / "part" / "t.csv"), table_before);  // nothing overwritten

  fs::remove(dir_ / "w" / "run00" / "measured.txt");  // seed 1's baseline: its variant goes too
  const CommandResult one = run(words({chainscope_binary(), args, "-o one/t.csv --work-dir w --finished"}));
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(table("one/t.csv").size(), 1u);  // seed 2's baseline alone
  fs::remove(dir_ / "w" / "run02" / "measured.txt");
  const CommandResult none = run(words({chainscope_binary(), args, "-o none/t.csv --work-dir w --finished"}));
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_NE(none.err.find("no run there has finished"), std::string::npos) << none.err;
  const CommandResult elsewhere = run(words({chainscope_binary(), args, "-o x/t.csv --work-dir empty --finished"}));
  EXPECT_EQ(elsewhere.exit_code, 1);
  EXPECT_NE(elsewhere.err.find("holds no earlier attempt"), std::string::npos) << elsewhere.err;
}

TEST_F(Sweep, ThreeMpiRanksShareTheRunsAndGiveTheSameSummary) {
  if (sanitized()) GTEST_SKIP() << "OpenMPI's own allocations are not chainscope's; the release suite runs this";
  ASSERT_TRUE(have_program("mpirun")) << "mpirun (Debian package openmpi-bin) is missing: run scripts/setup.sh";
  tiny_sweep();
  const CommandResult one = run(words({chainscope_binary(), "sweep sweep.toml -o one"}));
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const CommandResult mpi =
      run(words({"mpirun --allow-run-as-root --oversubscribe -n 3", chainscope_binary(), "sweep sweep.toml -o mpi"}));
  ASSERT_EQ(mpi.exit_code, 0) << mpi.out << mpi.err;
  EXPECT_NE(mpi.out.find("4 to run on 3 processes"), std::string::npos) << mpi.out;
  EXPECT_EQ(slurp(dir_ / "mpi" / "summary.csv"), slurp(dir_ / "one" / "summary.csv"));
  // The runs were shared: each ran once, on more than one rank.
  std::set<std::string> ranks;
  for (const auto& c : {"intruder.speed=0.01", "intruder.speed=0.008"})
    for (const auto& s : {"seed-1", "seed-2"})
      for (const auto& row : sim::read_csv_table(dir_ / "mpi" / c / s / "metrics.csv").rows)
        if (row.at("observable") == "rank") ranks.insert(row.at("value"));
  EXPECT_GE(ranks.size(), 2u);
  for (const auto& c : {"intruder.speed=0.01", "intruder.speed=0.008"})
    for (const auto& s : {"seed-1", "seed-2"}) {
      const std::string line = fmt::format("{}/{} done", c, s);
      const auto first = mpi.out.find(line);
      EXPECT_NE(first, std::string::npos) << line;
      EXPECT_EQ(mpi.out.find(line, first + 1), std::string::npos) << line << " ran twice";
    }
}

}  // namespace

namespace {

// `bench --seeds` on the same queue: two ranks give the summary one process gives.
TEST_F(Sweep, BenchEnsembleUnderMpirunGivesTheSameSummary) {
  if (sanitized()) GTEST_SKIP() << "OpenMPI's own allocations are not chainscope's; the release suite runs this";
  ASSERT_TRUE(have_program("mpirun")) << "mpirun (Debian package openmpi-bin) is missing: run scripts/setup.sh";
  tiny_scene();
  const std::string args = "bench --scene tiny.toml --seeds 2 --set run.duration=0.1 --machine t";
  const CommandResult one = run(words({chainscope_binary(), args, "-o one/t.csv --work-dir w1"}));
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const CommandResult mpi = run(words({"mpirun --allow-run-as-root --oversubscribe -n 2", chainscope_binary(), args,
                                       "-o mpi/t.csv --work-dir w2"}));
  ASSERT_EQ(mpi.exit_code, 0) << mpi.out << mpi.err;
  EXPECT_NE(mpi.out.find("4 runs of the tiny.toml on 2 processes"), std::string::npos) << mpi.out;
  EXPECT_NE(mpi.out.find("bench: rank 1:"), std::string::npos) << "rank 1 ran nothing: " << mpi.out;
  EXPECT_EQ(slurp(dir_ / "mpi" / "t-summary.csv"), slurp(dir_ / "one" / "t-summary.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "w2")) << "the work folder is removed at the end (no --keep)";
  // Without --work-dir the ranks would each take their own temporary folder.
  const CommandResult no_dir =
      run(words({"mpirun --allow-run-as-root --oversubscribe -n 2", chainscope_binary(), args, "-o x/t.csv"}));
  EXPECT_NE(no_dir.exit_code, 0);
  EXPECT_NE(no_dir.err.find("--work-dir"), std::string::npos) << no_dir.err;
}

}  // namespace

namespace {

TEST(SweepFiles, TheShippedSweepsLoad) {
  const fs::path dir = fs::path(CHAINSCOPE_SOURCE_DIR) / "data" / "sweeps";
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".toml") continue;
    ++files;
    SCOPED_TRACE(e.path().string());
    const apps::SweepPlan p = apps::load_sweep(e.path());
    EXPECT_EQ(p.runs.size(), p.cases.size() * static_cast<std::size_t>(p.seeds));
    EXPECT_GT(p.runs.front().cost, 0.0);
  }
  EXPECT_GE(files, 1u);
}

}  // namespace
