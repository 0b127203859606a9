// sim::CsvWriter: numbers in shortest round-trip form, text fields quoted when they must be.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "sim/io/csv_writer.hpp"

TEST(CsvWriter, QuotesTextWithCommasQuotesOrLineBreaks) {
  const auto path = std::filesystem::temp_directory_path() / "chainscope_test_report_csv.csv";
  {
    chainscope::sim::CsvWriter w(path, {"name", "value", "note"});
    w.row(std::string("reference, seed 1"), 0.1, "plain");
    w.row("say \"hi\"", 2, std::string("two\nlines"));
  }
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(),
            "name,value,note\n"
            "\"reference, seed 1\",0.1,plain\n"
            "\"say \"\"hi\"\"\",2,\"two\nlines\"\n");
  std::filesystem::remove(path);
}
