// The fabric and drag report sinks fed with hand-built frames (no run file): file names,
// exact stable columns (docs/analyses.md, section 10), one row per network x region x
// frame, the default window from the intruder's trajectory, and figures written as PNG.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "apps/plot.hpp"
#include "apps/report_drag.hpp"
#include "apps/report_fabric.hpp"
#include "apps/report_options.hpp"
#include "common/frame_builder.hpp"
#include "sim/model/errors.hpp"

namespace chainscope::apps {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

bool is_png(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  return in && std::string(sig + 1, 3) == "PNG";
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("chainscope_graph_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Cell [-1.25, 1.25]^2 (ROI x-range [-0.5, 0.5]); a row wall | g0 | g1 | intruder along x
// at y = 0.5. The intruder then moves along +x from x = -1 by 0.25 per frame
// (t = 0, 1, ..., 8 s): its centre is in the ROI's x-range at x = -0.5 .. 0.5, t = 2 .. 6 s
// (all values exact in float). The contact points stay those of the first layout.
graph::testing::FrameBuilder row_run() {
  graph::testing::FrameBuilder b(-1.25, 1.25, -1.25, 1.25);
  const int g0 = b.grain(-1.15, 0.5, 0.1), g1 = b.grain(-0.95, 0.5, 0.1);
  const int in = b.intruder(-0.75, 0.5, 0.1);
  b.touch_wall(g0, sim::kWallLeft, 1.0f);
  b.touch(g0, g1, 1.0f);
  b.touch(g1, in, 1.0f);
  return b;
}

void feed(sim::EventSink& sink, graph::testing::FrameBuilder& b, int frames) {
  sink.on_start(b.info);
  for (int k = 0; k < frames; ++k) {
    b.frame.index = static_cast<std::size_t>(k);
    b.frame.time = k;
    b.frame.position[4] = static_cast<float>(-1.0 + 0.25 * k);
    sim::DragSample d;
    d.time = k;
    d.force[0] = 3.0;
    d.force[1] = 4.0;
    d.force_max = 6.0;
    sink.on(sim::DragSampled{d});
    sink.on(sim::FrameReady{b.frame});
  }
  sink.on_finish();
}

TEST(FabricReport, FilesColumnsAndDefaultWindow) {
  const fs::path dir = fresh_dir("fabric");
  auto b = row_run();
  FabricOptions o;
  o.print_table = false;
  auto sink = make_fabric_report(o, dir);
  feed(*sink, b, 9);
  const auto f = lines(dir / "fabric" / "fabric.csv");
  ASSERT_FALSE(f.empty());
  EXPECT_EQ(f[0], "time,network,region,n,z,rho,r1,r2,angle_deg");
  EXPECT_EQ(f.size(), 1u + 9u * 3u * 11u);  // frames x networks x (cell, roi, I..IX)
  EXPECT_EQ(f[1].substr(0, 11), "0,all,cell,");
  // All three contacts are at the mean (1 N): none bearing. g0 (wall + g1) and g1 (g0 +
  // intruder) are non-rattlers along x: n = 2, Z = 2, rho = 2.
  EXPECT_EQ(f[1], "0,all,cell,2,2,2,2,0,0");
  EXPECT_EQ(f[12], "0,bearing,cell,0,0,0,0,0,0");
  const auto s = lines(dir / "fabric" / "fabric_summary.csv");
  ASSERT_EQ(s.size(), 1u + 33u);
  EXPECT_EQ(s[0], "network,region,window_start,window_end,z_mean,z_stderr,rho_mean,rho_stderr,frames,n_mean");
  // Window t = 2 .. 6 s: 5 frames, constant values: stderr 0.
  EXPECT_EQ(s[1], "all,cell,2,6,2,0,2,0,5,2");
  // Bearing has no non-rattler in any frame: no average (nan), 0 frames, n_mean 0.
  EXPECT_EQ(s[12], "bearing,cell,2,6,nan,nan,nan,nan,0,0");
  EXPECT_EQ(lines(dir / "fabric" / "chain_length.csv")[0], "time,length,length_over_dg,grains");
  EXPECT_EQ(lines(dir / "fabric" / "cavity.csv")[0], "time,area,area_over_intruder,length,cells");
  EXPECT_EQ(lines(dir / "fabric" / "cavity.csv").size(), 10u);
  for (const char* png : {"fabric_networks.png", "fabric_regions_rho.png", "fabric_regions_z.png", "chain_length.png",
                          "cavity.png"})
    EXPECT_TRUE(is_png(dir / "fabric" / png)) << png;
  fs::remove_all(dir);
}

TEST(FabricReport, StrideAndGivenWindow) {
  const fs::path dir = fresh_dir("stride");
  auto b = row_run();
  FabricOptions o;
  o.print_table = false;
  o.figures = false;
  o.stride = 3;  // frames 0, 3, 6
  o.window = graph::TimeWindow{2.5, 100.0};
  auto sink = make_fabric_report(o, dir);
  feed(*sink, b, 9);
  EXPECT_EQ(lines(dir / "fabric" / "fabric.csv").size(), 1u + 3u * 33u);
  EXPECT_EQ(lines(dir / "fabric" / "fabric_summary.csv")[1], "all,cell,3,6,2,0,2,0,2,2");
  fs::remove_all(dir);
}

TEST(DragReport, FilesAndSummary) {
  const fs::path dir = fresh_dir("drag");
  auto b = row_run();
  b.info.intruder_floor_friction = 0.5;
  DragOptions o;
  o.print_table = false;
  auto sink = make_drag_report(o, dir);
  feed(*sink, b, 9);
  const auto d = lines(dir / "drag" / "drag.csv");
  ASSERT_EQ(d.size(), 10u);
  EXPECT_EQ(d[0], "time,fx,fy,magnitude,force_max");
  EXPECT_EQ(d[1], "0,3,4,5,6");
  const auto s = lines(dir / "drag" / "drag_summary.csv");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0], "window_start,window_end,mean,stderr,std,max,intruder_floor_friction,samples");
  // Samples at t = 2..6 s, |F| = 5 N each, force_max 6 N.
  EXPECT_EQ(s[1], "2,6,5,0,0,6,0.5,5");
  EXPECT_TRUE(is_png(dir / "drag" / "drag.png"));
  fs::remove_all(dir);
}

TEST(ReportOptions, ParseAndReject) {
  const auto w = parse_window("1.5:20");
  EXPECT_EQ(w.start, 1.5);
  EXPECT_EQ(w.end, 20.0);
  EXPECT_TRUE(parse_window(":3").contains(-1e9));
  EXPECT_THROW(parse_window("3"), sim::InputError);
  EXPECT_THROW(parse_window("5:2"), sim::InputError);
  EXPECT_THROW(parse_window("a:2"), sim::InputError);
  const auto r = parse_regions("4x2", 0.5);
  EXPECT_EQ(r.columns, 4);
  EXPECT_EQ(r.rows, 2);
  EXPECT_THROW(parse_regions("0x3", 0.4), sim::InputError);
  EXPECT_THROW(parse_regions("3", 0.4), sim::InputError);
  EXPECT_THROW(parse_regions("3x3", 1.2), sim::InputError);
  EXPECT_EQ(parse_force("total"), graph::ForceMeasure::kTotal);
  EXPECT_THROW(parse_force("tangential"), sim::InputError);
  EXPECT_FALSE(parse_threshold("mean").has_value());
  EXPECT_EQ(*parse_threshold("0.25"), 0.25);
  EXPECT_THROW(parse_threshold("-1"), sim::InputError);
  EXPECT_THROW(parse_threshold("lots"), sim::InputError);
  AnalysisFlags f;
  f.stride = 0;
  EXPECT_THROW(f.parse(), sim::InputError);
}

TEST(Plot, NiceTicksAndFiles) {
  // [0, 1] in about 5 steps: 0, 0.2, ..., 1.
  const auto t = plot::nice_ticks(0.0, 1.0, 5);
  ASSERT_EQ(t.size(), 6u);
  EXPECT_DOUBLE_EQ(t[1], 0.2);
  // [-3.7, 12.2]: step 5 -> 0, 5, 10.
  EXPECT_EQ(plot::nice_ticks(-3.7, 12.2, 3), (std::vector<double>{0.0, 5.0, 10.0}));
  const fs::path dir = fresh_dir("plot");
  plot::Figure fig(1, 2, 600, 300);
  fig.panel(0, 0).add_line("a", {0, 1, 2}, {1, std::nan(""), 3});
  fig.panel(0, 1).add_line("b", {0}, {0});
  plot::save(fig, dir / "f.png");
  plot::save(fig, dir / "f.svg");
  EXPECT_TRUE(is_png(dir / "f.png"));
  EXPECT_NE(lines(dir / "f.svg").at(0).find("<?xml"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace chainscope::apps
