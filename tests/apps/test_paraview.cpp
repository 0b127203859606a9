// ParaView opens the XDMF file of a real run: Debian's pvpython, headless, reads frames of
// the tiny scene and compares point and line counts and fields with h5py
// (tests/apps/paraview_check.py; docs/run_file.md, "ParaView (XDMF)").
#include <gtest/gtest.h>

#include "common/tool_test.hpp"

namespace {

using namespace chainscope::testing;

class ParaView : public ToolTest {};

TEST_F(ParaView, ReadsTheXdmfOfARunAsH5pyReadsTheRunFile) {
  if (sanitized()) GTEST_SKIP() << "pvpython runs ParaView's own code, not chainscope's; the release suite runs this";
  ASSERT_TRUE(have_program("pvpython")) << "pvpython (Debian package python3-paraview) is missing: run scripts/setup.sh";
  const fs::path run_file = tiny_run();
  ASSERT_TRUE(fs::exists(dir_ / "run.xmf"));
  // An absolute path: ParaView's Xdmf3 reader resolves the run file against the .xmf's folder.
  const CommandResult r = run(words({"pvpython --force-offscreen-rendering", source_file("tests/apps/paraview_check.py"),
                                     in_quotes(dir_ / "run.xmf"), in_quotes(run_file)}));
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  // One line per frame checked: the first, the middle and the last.
  EXPECT_NE(r.out.find("frame 0: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("frame 10: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("frame 20: "), std::string::npos) << r.out;
}

}  // namespace
