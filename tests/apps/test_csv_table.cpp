// CsvTable reads back what CsvWriter writes: quoted fields with commas, quotes and line
// breaks, numbers to the last bit, empty and nan fields, and names the file on bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "apps/csv_table.hpp"
#include "apps/report_csv.hpp"
#include "sim/errors.hpp"

namespace fs = std::filesystem;
using chainscope::apps::CsvTable;
using chainscope::apps::CsvWriter;

TEST(CsvTable, ReadsBackWhatTheReportsWrite) {
  const fs::path p = fs::temp_directory_path() / ("chainscope_csv_table_" + std::to_string(::getpid()) + ".csv");
  {
    CsvWriter w(p, {"name", "value", "note"});
    w.row("reference, seed 13", 0.1 + 0.2, "plain");
    w.row("say \"hi\"", std::nan(""), "two\nlines");
    w.row("", 1e-300, "");
  }
  const CsvTable t = CsvTable::read(p);
  ASSERT_EQ(t.rows(), 3u);
  EXPECT_EQ(t.columns(), (std::vector<std::string>{"name", "value", "note"}));
  EXPECT_EQ(t.text(0, "name"), "reference, seed 13");
  EXPECT_EQ(t.number(0, "value"), 0.1 + 0.2);  // shortest round-trip form, read back exactly
  EXPECT_EQ(t.text(1, "name"), "say \"hi\"");
  EXPECT_TRUE(std::isnan(t.number(1, "value")));
  EXPECT_EQ(t.text(1, "note"), "two\nlines");
  EXPECT_EQ(t.number(2, "value"), 1e-300);
  EXPECT_TRUE(std::isnan(t.number(2, "name")));  // empty: no number
  EXPECT_TRUE(t.has("note"));
  EXPECT_FALSE(t.has("other"));
  EXPECT_THROW(t.text(0, "other"), chainscope::sim::InputError);
  fs::remove(p);
}

TEST(CsvTable, MissingFileAndTooManyFieldsNameTheFile) {
  const fs::path p = fs::temp_directory_path() / ("chainscope_csv_table_bad_" + std::to_string(::getpid()) + ".csv");
  try {
    CsvTable::read(p);
    ADD_FAILURE() << "no error for a missing file";
  } catch (const chainscope::sim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  }
  std::ofstream(p) << "a,b\n1,2,3\n";
  try {
    CsvTable::read(p);
    ADD_FAILURE() << "no error for a row with 3 fields under 2 columns";
  } catch (const chainscope::sim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("row 1"), std::string::npos) << e.what();
  }
  fs::remove(p);
}
