// docs/python.md: every recipe runs on a real run and its reports (tests/apps/
// python_recipes.py, each block on its own; the recipes' asserts tie each file to another
// that holds the same numbers), and every CSV the commands write is named on the page.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>

#include "common/tool_test.hpp"

namespace {

using namespace chainscope::testing;

class PythonRecipes : public ToolTest {};

TEST_F(PythonRecipes, EveryRecipeRunsAndEveryCsvIsCovered) {
  if (sanitized())
    GTEST_SKIP() << "the recipes check the documentation against files the release build writes; the "
                    "commands themselves run under ASan in their own tests";
  // A run and every report, in the folder layout python.md assumes.
  tiny_scene("scene.toml");
  ASSERT_EQ(run(words({chainscope_binary(), "simulate scene.toml --threads 1 -o run.h5"})).exit_code, 0);
  for (const char* report : {"track-chains", "fabric", "drag"}) {
    const CommandResult r = run(words({chainscope_binary(), report, "run.h5 -o ."}));
    ASSERT_EQ(r.exit_code, 0) << report << ": " << r.err;
  }
  ASSERT_EQ(run(words({chainscope_binary(), "scene scene.toml --pack grains.csv"})).exit_code, 0);
  std::ofstream(dir_ / "sweep.toml") << "scene = \"scene.toml\"\nseeds = 2\n";
  ASSERT_EQ(run(words({chainscope_binary(), "sweep sweep.toml -o sweep"})).exit_code, 0);
  fs::create_directories(dir_ / "bench" / "results");
  for (const char* f : {"cpp-2core.csv", "cpp-2core-ensemble-default-seeds-13-summary.csv"})
    fs::copy_file(fs::path(CHAINSCOPE_SOURCE_DIR) / "bench" / "results" / f, dir_ / "bench" / "results" / f);

  const fs::path page = fs::path(CHAINSCOPE_SOURCE_DIR) / "docs" / "python.md";
  const std::string doc = slurp(page);
  std::size_t blocks = 0;
  for (std::size_t at = doc.find("```python\n"); at != std::string::npos; at = doc.find("```python\n", at + 1)) ++blocks;
  ASSERT_GE(blocks, 10u);
  const CommandResult r = run(words({python(), source_file("tests/apps/python_recipes.py"), in_quotes(page)}));
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find(std::to_string(blocks) + " recipes ran"), std::string::npos) << r.out;

  // Every CSV written here has a recipe (the chain picture's network by its pattern).
  const std::regex chain_network(R"(chain_[0-9]+_network\.csv)");
  std::set<std::string> seen;
  for (const auto& e : fs::recursive_directory_iterator(dir_)) {
    if (e.path().extension() != ".csv") continue;
    std::string name = e.path().filename().string();
    if (std::regex_match(name, chain_network)) name = "chain_<ID>_network.csv";
    seen.insert(name);
    EXPECT_NE(doc.find(name), std::string::npos) << name << " is written but docs/python.md has no recipe for it";
  }
  EXPECT_GE(seen.size(), 17u);  // drag 2, fabric 4, chains 7, grains, bench 2, sweep 2
}

}  // namespace
