// The ensemble comparison of `chainscope bench --seeds`: paired samples with hand-worked
// means, differences and standard errors, and the plan's pairing of seeds.
#include <gtest/gtest.h>

#include <cmath>

#include "apps/bench_suite.hpp"
#include "sim/errors.hpp"

using namespace chainscope;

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

TEST(BenchEnsemble, PlanPairsEachSeedsReferenceWithItsSkips) {
  const apps::BenchPlan plan = apps::bench_ensemble_plan(true, 3);
  ASSERT_EQ(plan.variants.size(), 6u);
  for (std::size_t k = 0; k < 6; k += 2) {
    EXPECT_EQ(plan.variants[k].seed, k / 2 + 1);
    EXPECT_EQ(plan.variants[k + 1].seed, k / 2 + 1);
    EXPECT_FALSE(plan.variants[k].overrides.empty());  // every skip off
    EXPECT_TRUE(plan.variants[k + 1].overrides.empty());  // the defaults
  }
  EXPECT_THROW(apps::bench_ensemble_plan(true, 1), sim::InputError);
}

TEST(BenchEnsemble, PlanStartsAtTheFirstSeed) {
  const apps::BenchPlan plan = apps::bench_ensemble_plan(false, 2, 9);
  ASSERT_EQ(plan.variants.size(), 4u);
  EXPECT_EQ(plan.variants[0].seed, 9u);
  EXPECT_EQ(plan.variants[1].seed, 9u);
  EXPECT_EQ(plan.variants[2].seed, 10u);
  EXPECT_EQ(plan.variants[3].seed, 10u);
  EXPECT_EQ(plan.variants[3].name, "all skips, seed 10");
  EXPECT_THROW(apps::bench_ensemble_plan(false, 2, 0), sim::InputError);
}
