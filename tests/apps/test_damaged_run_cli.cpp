// A damaged run file is refused the same way by every command that reads it (exit 1, the
// dataset and row named): a contact with a body the file does not have, a position that is
// not finite. Before, render and drag drew and averaged such files and fabric printed nan.
#include <gtest/gtest.h>

#include <limits>

#include "common/cli_run.hpp"
#include "common/tiny_run.hpp"
#include "sim/io/run_writer.hpp"

namespace {

using chainscope::testing::CliTest;
using chainscope::testing::one_grain_frame;
using chainscope::testing::one_grain_info;
using namespace chainscope::sim;

class DamagedRun : public CliTest {
 protected:
  // Three frames; `damage` changes frame 1.
  template <class Damage>
  std::string write(const std::string& name, Damage damage) {
    const std::string p = path(name);
    RunWriter w(p);
    w.on_start(one_grain_info());
    for (std::size_t f = 0; f < 3; ++f) {
      Frame fr = one_grain_frame(f);
      if (f == 1) damage(fr);
      w.on(FrameReady{fr});
    }
    DragSample d;
    d.time = 2e-4;
    w.on(DragSampled{d});
    w.on_finish();
    return p;
  }
};

TEST_F(DamagedRun, BodyIndexOutOfRangeIsRefusedByEveryCommand) {
  const std::string run_file = write("run.h5", [](Frame& f) { f.contacts[0].body_a = 4000000000u; });
  for (const std::string& command : {"render " + run_file + " --time 1e-4 -o " + path("net.png"),
                                    "drag " + run_file + " --no-figures -o " + path("r"),
                                    "fabric " + run_file + " --no-figures -o " + path("r"),
                                    "track-chains " + run_file + " --no-figures -o " + path("r")}) {
    const auto r = run(command);
    EXPECT_EQ(r.exit_code, 1) << command << ": " << r.out << r.err;
    EXPECT_NE(r.err.find("/contacts/body_a"), std::string::npos) << command << ": " << r.err;
  }
}

TEST_F(DamagedRun, NonFinitePositionIsRefused) {
  const std::string run_file =
      write("run.h5", [](Frame& f) { f.position[1] = std::numeric_limits<float>::quiet_NaN(); });
  for (const char* command : {"fabric", "render"}) {
    const std::string extra = std::string(command) == "render" ? " --time 1e-4 -o " + path("net.png") : " -o " + path("r");
    const auto r = run(std::string(command) + " " + run_file + extra);
    EXPECT_EQ(r.exit_code, 1) << command << ": " << r.out << r.err;
    EXPECT_NE(r.err.find("/frames/position"), std::string::npos) << command << ": " << r.err;
  }
}

}  // namespace
