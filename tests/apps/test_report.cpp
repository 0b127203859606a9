// `chainscope report`: the page of a real run holds the tables of the CSV files it was
// made from and every figure, loads in headless Chromium with no console error and every
// image decoded (tests/apps/report_check.py), and bad input fails with exit code 1.
#include <gtest/gtest.h>

#include <fmt/core.h>

#include "sim/io/csv_table.hpp"
#include "common/tool_test.hpp"

namespace {

using namespace chainscope::testing;
using chainscope::sim::CsvRow;
using chainscope::sim::read_csv_table;

double number(const CsvRow& row, const std::string& column) {
  return chainscope::sim::csv_number(row, column, "a report CSV", 0);
}

class Report : public ToolTest {
 protected:
  // Runs the tiny scene and reports it into DIR/rep; returns the page's text.
  std::string report_page() {
    tiny_run();
    reported_ = run(words({chainscope_binary(), "report run.h5 -o rep"}));
    EXPECT_EQ(reported_.exit_code, 0) << reported_.err;
    EXPECT_NE(reported_.out.find("rep/report.html"), std::string::npos) << reported_.out;
    return slurp(dir_ / "rep" / "report.html");
  }
  CommandResult reported_;
};

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST_F(Report, PageHoldsTheReportsTablesFiguresAndLinks) {
  const std::string page = report_page();
  ASSERT_FALSE(page.empty());
  // The other commands' files are there, and the page links to them.
  for (const char* f : {"drag/drag.csv", "drag/drag_summary.csv", "fabric/fabric.csv", "fabric/fabric_summary.csv",
                        "fabric/cavity.csv", "fabric/chain_length.csv", "chains/chains.csv", "chains/breaks.csv",
                        "chains/creep.csv", "chains/creep_mean.csv", "chains/creep_extent.csv"}) {
    EXPECT_TRUE(fs::exists(dir_ / "rep" / f)) << f;
    EXPECT_NE(page.find(fmt::format("href=\"{}\"", f)), std::string::npos) << f;
  }
  // Every figure embedded: the network, F_D, three fabric figures, cavity, chain length,
  // and the drawn chain's four (the tiny run has broken chains) and the creep mean.
  EXPECT_EQ(count(page, "<img src=\"data:image/png;base64,"), count(page, "<img "));
  EXPECT_GE(count(page, "<img "), 12u);
  for (const char* alt : {"The force network at t =", "F_D(t), the averaging window", "Anisotropy rho and coordination",
                          "rho(t) per region", "Z(t) per region", "Area of the cavity", "Chain length:",
                          "just after it formed", "just after it broke", "F_D around the breaks", "Mean creep"})
    EXPECT_NE(page.find(alt), std::string::npos) << alt;
  EXPECT_EQ(page.find("src=\"http"), std::string::npos) << "the page must not load anything from elsewhere";
  EXPECT_EQ(page.find("<script"), std::string::npos);
  // Its numbers are those of the CSV files.
  const CsvRow drag = read_csv_table(dir_ / "rep" / "drag" / "drag_summary.csv").rows.at(0);
  EXPECT_NE(page.find(fmt::format("{:.4g} &plusmn; {:.2g}", number(drag, "mean"), number(drag, "stderr"))),
            std::string::npos);
  const auto fabric = read_csv_table(dir_ / "rep" / "fabric" / "fabric_summary.csv").rows;
  ASSERT_EQ(fabric.size(), 3u * 11u);  // three networks x (cell, roi, I..IX)
  for (const CsvRow& row : fabric) {
    if (row.at("frames") == "0") continue;
    const std::string cell =
        fmt::format("<td>{:.4g} &plusmn; {:.2g}</td><td>{:.4g} &plusmn; {:.2g}</td>", number(row, "z_mean"),
                    number(row, "z_stderr"), number(row, "rho_mean"), number(row, "rho_stderr"));
    EXPECT_NE(page.find(cell), std::string::npos) << row.at("network") << " " << row.at("region");
  }
  const auto chains = read_csv_table(dir_ / "rep" / "chains" / "chains.csv").rows;
  std::size_t broken = 0;
  for (const char* orientation : {"parallel", "transverse"}) {
    std::size_t n = 0, b = 0;
    for (const CsvRow& row : chains)
      if (row.at("orientation") == orientation) ++n, b += row.at("broken_time").empty() ? 0 : 1;
    if (n > 0) {
      EXPECT_NE(page.find(fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td></tr>", orientation, n, b)),
                std::string::npos)
          << orientation;
    }
    broken += b;
  }
  EXPECT_GT(broken, 0u);
  EXPECT_NE(reported_.out.find(fmt::format("{} chains ({} broken)", chains.size(), broken)), std::string::npos)
      << reported_.out;
}

TEST_F(Report, LoadsInChromiumWithEveryImageAndNoConsoleError) {
  if (sanitized()) GTEST_SKIP() << "Chromium runs its own code, not chainscope's; the release suite runs this";
  ASSERT_TRUE(have_program("chromium")) << "chromium (Debian package chromium) is missing: run scripts/setup.sh";
  const std::string page = report_page();
  const CommandResult r = run(words({python(), source_file("tests/apps/report_check.py"), "rep/report.html",
                                     std::to_string(count(page, "<img "))}));
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("loaded with no console error"), std::string::npos) << r.out;
}

TEST_F(Report, BadInputFailsWithExitCodeOneAndWritesNothing) {
  const CommandResult missing = run(words({chainscope_binary(), "report nothing.h5 -o rep"}));
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("nothing.h5"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(dir_ / "rep"));
  tiny_scene();
  ASSERT_EQ(run(words({chainscope_binary(), "simulate tiny.toml --threads 1 -o bare.h5 --set output.contacts=false"}))
                .exit_code,
            0);
  const CommandResult bare = run(words({chainscope_binary(), "report bare.h5 -o rep"}));
  EXPECT_EQ(bare.exit_code, 1);
  EXPECT_NE(bare.err.find("output.contacts"), std::string::npos) << bare.err;
  EXPECT_FALSE(fs::exists(dir_ / "rep" / "report.html"));
  const CommandResult flag = run(words({chainscope_binary(), "report bare.h5 --regions 0x3"}));
  EXPECT_EQ(flag.exit_code, 1);
  EXPECT_NE(flag.err.find("--regions"), std::string::npos) << flag.err;
}

}  // namespace
