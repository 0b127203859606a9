// In-situ and offline reports are identical: the demo scene runs for 0.05 s with the
// fabric and drag reports subscribed next to the run writer, then the written run file is
// replayed into fresh reports; every CSV must match byte for byte.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "apps/report_drag.hpp"
#include "apps/report_fabric.hpp"
#include "common/slurp.hpp"
#include "demo_scene.hpp"
#include "sim/io/run_reader.hpp"
#include "sim/io/run_writer.hpp"
#include "sim/scene/scene_loader.hpp"
#include "sim/simulation.hpp"

namespace chainscope::apps {
namespace {

namespace fs = std::filesystem;

using test::slurp;

TEST(InSitu, SameReportsAsOffline) {
  const fs::path dir = fs::temp_directory_path() / ("chainscope_insitu_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const sim::Scene scene = sim::load_scene_string(kDemoSceneToml, "built-in demo scene", {},
                                                  {"run.duration=0.05", "run.frame_interval=0.005"});
  sim::Simulation simulation(scene, sim::scene_to_toml(scene), 1);
  simulation.prepare();

  FabricOptions fo;
  fo.print_table = false;
  fo.figures = false;
  fo.window = graph::TimeWindow{0.01, 0.04};  // the intruder does not reach the ROI in 0.05 s
  DragOptions dro;
  dro.print_table = false;
  dro.figures = false;
  {
    sim::EventBus bus;
    sim::RunWriter writer(dir / "run.h5");
    FabricReport fabric(fo, dir / "insitu");
    DragReport drag(dro, dir / "insitu");
    bus.subscribe(writer);
    bus.subscribe(fabric);
    bus.subscribe(drag);
    simulation.run(bus);
    EXPECT_GE(fabric.frames_analysed(), 10u);
    EXPECT_GT(drag.samples(), 10u);
  }
  {
    sim::EventBus bus;
    FabricReport fabric(fo, dir / "offline");
    DragReport drag(dro, dir / "offline");
    bus.subscribe(fabric);
    bus.subscribe(drag);
    sim::RunReader(dir / "run.h5").replay(bus);
  }
  for (const char* f : {"fabric/fabric.csv", "fabric/fabric_summary.csv", "fabric/chain_length.csv", "fabric/cavity.csv",
                        "drag/drag.csv", "drag/drag_summary.csv"}) {
    const std::string a = slurp(dir / "insitu" / f), b = slurp(dir / "offline" / f);
    EXPECT_GT(a.size(), 50u) << f;
    EXPECT_TRUE(a == b) << f << " differs between in-situ and offline";
  }
  // The summary has real numbers over the given window (no "nan" on the all/cell line).
  const std::string summary = slurp(dir / "insitu" / "fabric/fabric_summary.csv");
  const auto line = summary.substr(summary.find("all,cell,"), summary.find('\n', summary.find("all,cell,")) - summary.find("all,cell,"));
  EXPECT_EQ(line.find("nan"), std::string::npos) << line;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace chainscope::apps
