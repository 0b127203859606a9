// The ensemble comparison of `chainscope bench --seeds`: paired samples with hand-worked
// means, differences and standard errors, the plans' pairing of seeds and rules, the
// summary's pairing by (rule, kind, seed), and its run table read back for --combine.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "apps/bench_suite.hpp"
#include "sim/io/csv_table.hpp"
#include "sim/model/errors.hpp"

using namespace chainscope;

namespace {

apps::BenchResult result(std::string rule, std::string kind, std::string baseline, std::uint64_t seed, double drag,
                         double z = 3.0) {
  apps::BenchResult r;
  r.variant.rule = std::move(rule);
  r.variant.kind = std::move(kind);
  r.variant.baseline_kind = std::move(baseline);
  r.variant.seed = seed;
  r.drag = {drag, 0.01};
  r.z = {z, 0.01};
  return r;
}

const apps::EnsembleRow& row_of(const std::vector<apps::EnsembleRow>& rows, const std::string& rule,
                                const std::string& kind, const std::string& observable) {
  for (const auto& r : rows)
    if (r.rule == rule && r.kind == kind && r.observable == observable) return r;
  throw std::runtime_error("no row " + rule + "/" + kind + "/" + observable);
}

}  // namespace

TEST(BenchEnsemble, PairedDifferencesAndStandardErrors) {
  // reference 1, 2, 3, 4: mean 2.5, sample variance 5/3, se = sqrt(5/3 / 4).
  // variant = reference + (0.1, 0.3, 0.1, 0.3): differences mean 0.2, sample variance
  // 4 * 0.01 / 3, se = sqrt(0.04 / 3 / 4) = 0.0577350...
  const apps::PairedComparison c = apps::compare_paired({1, 2, 3, 4}, {1.1, 2.3, 3.1, 4.3});
  EXPECT_EQ(c.pairs, 4u);
  EXPECT_DOUBLE_EQ(c.reference.value, 2.5);
  EXPECT_NEAR(c.reference.stderr_, std::sqrt(5.0 / 3.0 / 4.0), 1e-12);
  EXPECT_NEAR(c.variant.value, 2.7, 1e-12);
  EXPECT_NEAR(c.difference.value, 0.2, 1e-12);
  EXPECT_NEAR(c.difference.stderr_, std::sqrt(0.04 / 3.0 / 4.0), 1e-12);
  // Pairing removes what the pairs share: the difference's error is far below the
  // spread of either set.
  EXPECT_LT(c.difference.stderr_, 0.1 * c.reference.stderr_);
}

TEST(BenchEnsemble, UnequalOrEmptySamplesAreRefused) {
  EXPECT_THROW(apps::compare_paired({1, 2}, {1}), sim::InputError);
  EXPECT_THROW(apps::compare_paired({}, {}), sim::InputError);
}

TEST(BenchEnsemble, SkipsPlanPairsEachSeedsReferenceWithItsSkips) {
  const apps::BenchPlan plan = apps::bench_ensemble_plan(apps::BenchComparison::kSkips, 3, 1, {"coulomb"}, 3.2e-6);
  ASSERT_EQ(plan.variants.size(), 6u);
  for (std::size_t k = 0; k < 6; k += 2) {
    EXPECT_EQ(plan.variants[k].seed, k / 2 + 1);
    EXPECT_EQ(plan.variants[k + 1].seed, k / 2 + 1);
    EXPECT_TRUE(plan.variants[k].is_baseline());
    EXPECT_EQ(plan.variants[k + 1].baseline_kind, "reference");
    EXPECT_GT(plan.variants[k].overrides.size(), 1u);      // every skip off, and the rule
    EXPECT_EQ(plan.variants[k + 1].overrides.size(), 1u);  // the rule alone: default skips
    EXPECT_EQ(plan.variants[k + 1].overrides.front(), "basal.rule=coulomb");
  }
  EXPECT_THROW(apps::bench_ensemble_plan(apps::BenchComparison::kSkips, 1, 1, {"coulomb"}, 3.2e-6), sim::InputError);
  EXPECT_THROW(apps::bench_ensemble_plan(apps::BenchComparison::kSkips, 2, 0, {"coulomb"}, 3.2e-6), sim::InputError);
  EXPECT_THROW(apps::bench_ensemble_plan(apps::BenchComparison::kSkips, 2, 1, {}, 3.2e-6), sim::InputError);
}

TEST(BenchEnsemble, DtPlanLaddersEachRuleAgainstItsOwnDt) {
  const apps::BenchPlan plan = apps::bench_ensemble_plan(apps::BenchComparison::kDt, 2, 9, {"creep", "stop"}, 4e-6);
  ASSERT_EQ(plan.variants.size(), 2u * 2u * 4u);
  const apps::BenchVariant& first = plan.variants[0];
  EXPECT_EQ(first.seed, 9u);
  EXPECT_EQ(first.rule, "creep");
  EXPECT_TRUE(first.is_baseline());
  EXPECT_EQ(plan.variants[1].kind, "all skips, dt x2");
  EXPECT_EQ(plan.variants[1].baseline_kind, "all skips");
  EXPECT_EQ(plan.variants[1].overrides, (std::vector<std::string>{"run.dt=8e-06", "basal.rule=creep"}));
  EXPECT_EQ(plan.variants[2].overrides.front(), "run.dt=1.6e-05");
  EXPECT_EQ(plan.variants[3].overrides.front(), "run.dt=auto");
  EXPECT_EQ(plan.variants[4].rule, "stop");
  EXPECT_EQ(plan.variants[15].seed, 10u);
  EXPECT_EQ(plan.variants[15].name(), "stop: all skips, dt auto, seed 10");
}

// --rung picks rungs of the ladder, in the ladder's order, each against the seed's baseline.
TEST(BenchEnsemble, DtPlanRunsOnlyTheRungsAsked) {
  const apps::BenchPlan plan =
      apps::bench_ensemble_plan(apps::BenchComparison::kDt, 2, 25, {"creep"}, 4e-6, {"auto", "x4"});
  ASSERT_EQ(plan.variants.size(), 2u * 3u);
  EXPECT_TRUE(plan.variants[0].is_baseline());
  EXPECT_EQ(plan.variants[1].name(), "creep: all skips, dt x4, seed 25");
  EXPECT_EQ(plan.variants[1].overrides.front(), "run.dt=1.6e-05");
  EXPECT_EQ(plan.variants[2].name(), "creep: all skips, dt auto, seed 25");
  EXPECT_EQ(plan.variants[2].baseline_kind, "all skips");
  EXPECT_EQ(plan.variants[5].seed, 26u);
  EXPECT_THROW(apps::bench_ensemble_plan(apps::BenchComparison::kDt, 2, 1, {"creep"}, 4e-6, {"x3"}), sim::InputError);
}

// --baselines: the plan's baselines that earlier tables hold (same rule, kind, seed, threads,
// overrides and dt) leave the plan and come back as those tables' results; the rest runs.
TEST(BenchEnsemble, EarlierBaselinesLeaveThePlanAndTheirNumbersAreKept) {
  apps::BenchPlan plan = apps::bench_ensemble_plan(apps::BenchComparison::kDt, 3, 5, {"creep"}, 4e-6, {"x2"});
  ASSERT_EQ(plan.variants.size(), 6u);
  const std::vector<apps::BenchVariant> planned = plan.variants;
  const auto earlier_of = [&](std::size_t i, double drag) {
    const apps::BenchVariant& v = planned[i];
    apps::BenchResult r = result("creep", v.kind, v.baseline_kind, v.seed, drag);
    r.variant.overrides = v.overrides;
    r.dt = 4e-6;
    return r;
  };
  std::vector<apps::BenchResult> earlier{earlier_of(0, 0.21), earlier_of(2, 0.23)};  // seeds 5 and 6
  earlier.push_back(earlier_of(1, 0.5));  // a rung of seed 5: never taken, rungs are run
  apps::BenchResult other_set = earlier_of(4, 0.3);  // seed 7 with another --set: not the same run
  other_set.variant.overrides.push_back("speed.sleep=false");
  earlier.push_back(other_set);
  apps::BenchResult other_dt = earlier_of(4, 0.3);  // seed 7 at another dt
  other_dt.dt = 8e-6;
  earlier.push_back(other_dt);

  const auto taken = apps::take_earlier_baselines(plan, earlier, 4e-6);
  ASSERT_EQ(taken.size(), 2u);
  EXPECT_EQ(taken[0].variant.seed, 5u);
  EXPECT_EQ(taken[0].drag.value, 0.21);
  EXPECT_EQ(taken[1].variant.seed, 6u);
  EXPECT_EQ(taken[1].drag.value, 0.23);
  ASSERT_EQ(plan.variants.size(), 4u);  // three rungs and seed 7's baseline
  EXPECT_EQ(plan.variants[0].name(), "creep: all skips, dt x2, seed 5");
  EXPECT_EQ(plan.variants[1].name(), "creep: all skips, dt x2, seed 6");
  EXPECT_EQ(plan.variants[2].name(), "creep: all skips, seed 7");
  EXPECT_EQ(plan.variants[3].name(), "creep: all skips, dt x2, seed 7");

  // One baseline twice with different numbers: tables of different scenes or builds.
  apps::BenchPlan again = apps::bench_ensemble_plan(apps::BenchComparison::kDt, 2, 5, {"creep"}, 4e-6, {"x2"});
  std::vector<apps::BenchResult> clash{earlier_of(0, 0.21), earlier_of(0, 0.22)};
  EXPECT_THROW(apps::take_earlier_baselines(again, clash, 4e-6), sim::InputError);
  std::vector<apps::BenchResult> same{earlier_of(0, 0.21), earlier_of(0, 0.21)};
  EXPECT_EQ(apps::take_earlier_baselines(again, same, 4e-6).size(), 1u);
}

// --combine of tables that repeat a baseline (one written with --baselines): the same run
// with the same measurements counts once, whatever its wall time; a run that measured
// otherwise is kept twice, and the summary refuses it.
TEST(BenchEnsemble, RepeatedRunsCountOnceUnlessTheyDiffer) {
  std::vector<apps::BenchResult> rs{result("creep", "all skips", "all skips", 3, 0.2),
                                    result("creep", "all skips, dt x2", "all skips", 3, 0.21)};
  apps::BenchResult again = rs[0];
  again.wall_seconds = 99.0;
  rs.push_back(again);
  const auto once = apps::without_repeats(rs);
  ASSERT_EQ(once.size(), 2u);
  EXPECT_EQ(apps::summarise_ensemble(once).front().comparison.pairs, 1u);
  apps::BenchResult other = rs[0];
  other.drag.value = 0.3;
  rs.push_back(other);
  EXPECT_EQ(apps::without_repeats(rs).size(), 3u);
  EXPECT_THROW(apps::summarise_ensemble(apps::without_repeats(rs)), sim::InputError);
}

TEST(BenchEnsemble, SinglePlanReadsEveryRunAgainstItsRulesReference) {
  const apps::BenchPlan plan = apps::bench_plan(true, {"coulomb", "creep"}, 3.2e-6);
  // quick: reference, all skips, 2 threads (first rule only), x2, x4, auto.
  ASSERT_EQ(plan.variants.size(), 6u + 5u);
  for (const auto& v : plan.variants) EXPECT_EQ(v.baseline_kind, "reference") << v.name();
  EXPECT_EQ(plan.variants[6].rule, "creep");
  EXPECT_TRUE(plan.variants[6].is_baseline());
  EXPECT_EQ(apps::bench_plan(false, {"coulomb"}, 3.2e-6).variants.size(), 10u);
}

// Two rules, three seeds; the stop rule's dt x2 runs give 10 % less drag in every seed.
TEST(BenchEnsemble, SummaryPairsEachRunWithItsRulesAndSeedsBaseline) {
  std::vector<apps::BenchResult> rs;
  const double base[] = {0.20, 0.25, 0.18};
  for (std::uint64_t s = 1; s <= 3; ++s) {
    const double b = base[s - 1];
    rs.push_back(result("creep", "all skips", "all skips", s, b, 3.0));
    rs.push_back(result("creep", "all skips, dt x2", "all skips", s, b + 0.001 * static_cast<double>(s), 3.0 + 0.001));
    rs.push_back(result("stop", "all skips, dt x2", "all skips", s, 0.9 * (b + 0.1)));
    rs.push_back(result("stop", "all skips", "all skips", s, b + 0.1));  // its baseline comes after it
  }
  const auto rows = apps::summarise_ensemble(rs);
  ASSERT_EQ(rows.size(), 2u * 5u);
  const auto& creep = row_of(rows, "creep", "all skips, dt x2", "drag");
  EXPECT_EQ(creep.comparison.pairs, 3u);
  EXPECT_NEAR(creep.comparison.difference.value, 0.002, 1e-12);  // (0.001 + 0.002 + 0.003) / 3
  EXPECT_NEAR(creep.comparison.difference.stderr_, 0.001 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(creep.bar, 0.02 * 0.21, 1e-12);
  EXPECT_TRUE(creep.within);
  EXPECT_TRUE(creep.resolved);
  const auto& stop = row_of(rows, "stop", "all skips, dt x2", "drag");
  EXPECT_NEAR(stop.comparison.difference.value, -0.1 * 0.31, 1e-12);
  EXPECT_FALSE(stop.within);
  const auto& z = row_of(rows, "creep", "all skips, dt x2", "z");
  EXPECT_NEAR(z.comparison.difference.value, 0.001, 1e-12);
  EXPECT_EQ(z.bar, 0.01);
  EXPECT_TRUE(z.within);
  EXPECT_TRUE(std::isnan(row_of(rows, "creep", "all skips, dt x2", "breaks").bar));

  // A seed without its baseline, or a run twice, is refused.
  std::vector<apps::BenchResult> lacking(rs.begin(), rs.begin() + 2);
  lacking.push_back(result("creep", "all skips, dt x2", "all skips", 7, 0.2));
  EXPECT_THROW(apps::summarise_ensemble(lacking), sim::InputError);
  std::vector<apps::BenchResult> twice(rs.begin(), rs.begin() + 2);
  twice.push_back(rs[1]);
  EXPECT_THROW(apps::summarise_ensemble(twice), sim::InputError);
}

// A failed run leaves its seed out of the pairs: a failed baseline silently for each of its
// kinds (nothing to compare with), a failed variant counted, and its kind not within its bars.
TEST(BenchEnsemble, FailedRunsLeaveTheirSeedsOutOfThePairs) {
  std::vector<apps::BenchResult> rs;
  const double base[] = {0.20, 0.25, 0.18, 0.22};
  for (std::uint64_t s = 1; s <= 4; ++s) {
    rs.push_back(result("creep", "all skips", "all skips", s, base[s - 1]));
    rs.push_back(result("creep", "all skips, dt x2", "all skips", s, base[s - 1] + 0.001));
    rs.push_back(result("creep", "all skips, dt x4", "all skips", s, base[s - 1] + 0.001));
  }
  rs[3 * 1].failure = "blow-up at step 5";      // seed 2's baseline
  rs[3 * 2 + 2].failure = "blow-up at step 9";  // seed 3's x4
  const auto rows = apps::summarise_ensemble(rs);
  const auto& x2 = row_of(rows, "creep", "all skips, dt x2", "drag");
  EXPECT_EQ(x2.comparison.pairs, 3u);  // seeds 1, 3, 4
  EXPECT_EQ(x2.failed, 0u);
  EXPECT_NEAR(x2.comparison.reference.value, (0.20 + 0.18 + 0.22) / 3, 1e-12);
  EXPECT_NEAR(x2.comparison.difference.value, 0.001, 1e-12);
  EXPECT_TRUE(x2.within);
  const auto& x4 = row_of(rows, "creep", "all skips, dt x4", "drag");
  EXPECT_EQ(x4.comparison.pairs, 2u);  // seeds 1 and 4
  EXPECT_EQ(x4.failed, 1u);
  EXPECT_NEAR(x4.comparison.difference.value, 0.001, 1e-12);
  EXPECT_FALSE(x4.within);  // the difference is inside the bar, but a run of the kind failed
}

TEST(BenchEnsemble, RunTableIsReadBackWithQuotedNames) {
  const auto dir = std::filesystem::temp_directory_path() / ("chainscope_bench_table_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / "t.csv";
  {
    std::ofstream f(path);
    f << "machine,variant,kind,baseline,rule,threads,overrides,dt,grains,steps,wall_seconds,ns_per_grain_step,"
         "awake_fraction,rebuilds,drag_mean,drag_stderr,z_mean,z_stderr,rho_mean,rho_stderr,length_over_dg,"
         "length_stderr,breaks,seed\n"
      << "m,\"creep: all skips, dt x2, seed 4\",\"all skips, dt x2\",all skips,creep,1,run.dt=6.4e-06 basal.rule=creep,"
         "6.4e-06,486,100,1.5,9.5,1,12,0.21,0.01,3.01,0.02,0.2,0.01,15,0.3,9,4\n";
  }
  const auto rs = apps::read_bench_table(path);
  ASSERT_EQ(rs.size(), 1u);
  EXPECT_EQ(rs[0].variant.kind, "all skips, dt x2");
  EXPECT_EQ(rs[0].variant.baseline_kind, "all skips");
  EXPECT_EQ(rs[0].variant.rule, "creep");
  EXPECT_EQ(rs[0].variant.seed, 4u);
  EXPECT_EQ(rs[0].variant.overrides, (std::vector<std::string>{"run.dt=6.4e-06", "basal.rule=creep"}));
  EXPECT_EQ(rs[0].drag.value, 0.21);
  EXPECT_EQ(rs[0].z.value, 3.01);
  EXPECT_EQ(rs[0].breaks.value, 9.0);
  EXPECT_EQ(rs[0].breaks.stderr_, 3.0);

  {
    std::ofstream f(path);
    f << "machine,variant\nm,x\n";
  }
  EXPECT_THROW(apps::read_bench_table(path), sim::InputError);  // not a bench table
  {
    std::ofstream f(path);
    f << "a,b\n1,\"open\n";
  }
  EXPECT_THROW(sim::read_csv_table(path), sim::InputError);  // unterminated quote
  std::filesystem::remove_all(dir);
}

TEST(CsvTable, QuotedFieldsHoldCommasQuotesAndLineBreaks) {
  const auto dir = std::filesystem::temp_directory_path() / ("chainscope_csv_table_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / "t.csv";
  {
    std::ofstream f(path, std::ios::binary);
    f << "a,b,c\r\n1,\"x, \"\"y\"\"\nz\",\r\n\n4,5\n";
  }
  const sim::CsvTable t = sim::read_csv_table(path);
  EXPECT_EQ(t.columns, (std::vector<std::string>{"a", "b", "c"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0].at("b"), "x, \"y\"\nz");
  EXPECT_EQ(t.rows[0].at("c"), "");
  EXPECT_EQ(t.rows[1].at("b"), "5");
  EXPECT_EQ(t.rows[1].count("c"), 0u);
  EXPECT_EQ(sim::csv_number(t.rows[1], "a", path, 3), 4.0);
  EXPECT_TRUE(std::isnan(sim::csv_number(t.rows[0], "c", path, 2)));
  EXPECT_THROW(sim::csv_number(t.rows[0], "b", path, 2), sim::InputError);
  std::filesystem::remove_all(dir);
}
