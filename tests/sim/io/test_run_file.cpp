// The HDF5 run file (docs/run_file.md): round trip through RunWriter and RunReader, the
// `.part` rename, replay order, bad files, and a writer killed with SIGKILL.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <algorithm>
#include <string>
#include <vector>

#include "common/folder_test.hpp"
#include "sim/model/errors.hpp"
#include "sim/io/run_reader.hpp"
#include "sim/io/run_writer.hpp"

// The test writes foreign HDF5 files itself; Debian keeps hdf5.h in a subfolder.
#if __has_include(<hdf5.h>)
#include <hdf5.h>
#else
#include <hdf5/serial/hdf5.h>
#endif

namespace fs = std::filesystem;
using namespace chainscope::sim;

namespace {

using RunFileTest = chainscope::testing::FolderTest;

constexpr double kDt = 2.5e-6;

RunInfo make_info(std::size_t grains) {
  RunInfo info;
  // A scene with a grain file that does not exist where the run file is read.
  info.scene_toml =
      "[cell]\nwidth = 0.2\nheight = 0.15\n[grains]\nfile = \"grains.csv\"\n"
      "[intruder]\nstart = [-0.05, 0.0]\nend = [0.05, 0.0]\nspeed = 0.004\n";
  info.created = "2024-05-01T12:34:56Z";
  info.dt = kDt;
  info.intruder_floor_friction = 0.4242;
  for (std::size_t i = 0; i < grains; ++i) {
    const double r = i % 3 == 0 ? 0.0025 : 0.002;
    info.bodies.radius.push_back(r);
    info.bodies.mass.push_back(1280.0 * M_PI * r * r * 0.0032);
    info.bodies.kind.push_back(static_cast<std::uint8_t>(BodyKind::kGrain));
  }
  info.bodies.radius.push_back(0.008);
  info.bodies.mass.push_back(0.0056);
  info.bodies.kind.push_back(static_cast<std::uint8_t>(BodyKind::kIntruder));
  info.walls = {-0.1, 0.1, -0.075, 0.075};
  return info;
}

// Deterministic, irregular numbers so that a mix-up of rows or columns shows.
float value(std::size_t f, std::size_t i, int k) {
  return static_cast<float>(std::sin(0.37 * f + 1.3 * i + 0.71 * k) * (1.0 + 1e-3 * i));
}

Frame make_frame(std::size_t f, std::size_t bodies, std::size_t contacts) {
  Frame fr;
  fr.index = f;
  fr.step = static_cast<std::int64_t>(100 * f);
  fr.time = fr.step * kDt;
  for (std::size_t i = 0; i < bodies; ++i) {
    fr.position.push_back(value(f, i, 0));
    fr.position.push_back(value(f, i, 1));
    fr.velocity.push_back(value(f, i, 2));
    fr.velocity.push_back(value(f, i, 3));
    fr.angle.push_back(value(f, i, 4));
    fr.angular_velocity.push_back(value(f, i, 5));
  }
  for (std::size_t c = 0; c < contacts; ++c) {
    ContactRecord r;
    r.body_a = static_cast<std::uint32_t>((7 * c + f) % bodies);
    r.body_b = c % 5 == 4 ? -static_cast<std::int32_t>(1 + c % 4) : static_cast<std::int32_t>((3 * c + 1) % bodies);
    r.normal_force = std::abs(value(f, c, 6));
    r.tangential_force = value(f, c, 7);
    r.normal[0] = value(f, c, 8);
    r.normal[1] = value(f, c, 9);
    r.point[0] = value(f, c, 10);
    r.point[1] = value(f, c, 11);
    fr.contacts.push_back(r);
  }
  return fr;
}

struct RunData {
  RunInfo info;
  std::vector<Frame> frames;
  std::vector<DragSample> drag;
  std::vector<ContactEvent> events;
};

// Frames every 100 steps, a drag sample every 50 steps, events at irregular steps,
// the number of contacts varying (frame 2 has none).
RunData make_run(std::size_t frame_count, std::size_t grains = 40) {
  RunData run;
  run.info = make_info(grains);
  const std::size_t bodies = grains + 1;
  for (std::size_t f = 0; f < frame_count; ++f) run.frames.push_back(make_frame(f, bodies, f == 2 ? 0 : 13 + 5 * f));
  const std::int64_t last = static_cast<std::int64_t>(100 * (frame_count > 0 ? frame_count - 1 : 0));
  for (std::int64_t s = 50; s <= last + 50; s += 50) {
    DragSample d;
    d.time = s * kDt;
    d.force[0] = 1e-3 * s;
    d.force[1] = -2e-4 * s + 1.0 / 3.0;
    d.force_max = 1.5e-3 * s;
    run.drag.push_back(d);
  }
  for (std::int64_t s = 1; s <= last + 30; s += 37) {
    ContactEvent e;
    e.step = s;
    e.time = s * kDt;
    e.kind = (s / 37) % 2 == 0 ? ContactEventKind::kMade : ContactEventKind::kBroken;
    e.body_a = static_cast<std::uint32_t>(s % bodies);
    e.body_b = s % 3 == 0 ? kWallTop : static_cast<std::int32_t>((s + 1) % bodies);
    run.events.push_back(e);
  }
  return run;
}

// Feeds a run to a sink in the simulator's order (event_sink.hpp).
void feed(EventSink& sink, const RunData& run, std::size_t frames_to_send, bool finish) {
  sink.on_start(run.info);
  std::size_t ie = 0, id = 0;
  // Events and drag samples up to a step, in step order, an event before a sample of its step.
  auto until = [&](std::int64_t step) {
    while (true) {
      const bool ev = ie < run.events.size() && run.events[ie].step <= step;
      const bool dr = id < run.drag.size() && std::llround(run.drag[id].time / kDt) <= step;
      if (!ev && !dr) return;
      if (ev && (!dr || run.events[ie].step <= std::llround(run.drag[id].time / kDt))) {
        const ContactEvent& e = run.events[ie++];
        if (e.kind == ContactEventKind::kMade) sink.on(ContactMade{e}); else sink.on(ContactBroken{e});
      } else {
        sink.on(DragSampled{run.drag[id++]});
      }
    }
  };
  for (std::size_t f = 0; f < frames_to_send; ++f) {
    until(run.frames[f].step);
    sink.on(FrameReady{run.frames[f]});
  }
  if (!finish) return;
  until(std::numeric_limits<std::int64_t>::max());
  sink.on_finish();
}

// Sends what feed(sink, run, sent, false) did not: the remaining frames, events and drag
// samples, then on_finish.
void feed_rest(EventSink& sink, const RunData& run, std::size_t sent) {
  std::size_t ie = 0, id = 0;
  const auto until = [&](std::int64_t step) {
    for (; ie < run.events.size() && run.events[ie].step <= step; ++ie) {
      const ContactEvent& e = run.events[ie];
      if (e.kind == ContactEventKind::kMade) sink.on(ContactMade{e}); else sink.on(ContactBroken{e});
    }
    for (; id < run.drag.size() && std::llround(run.drag[id].time / kDt) <= step; ++id) sink.on(DragSampled{run.drag[id]});
  };
  const std::int64_t done = sent > 0 ? run.frames[sent - 1].step : -1;
  while (ie < run.events.size() && run.events[ie].step <= done) ++ie;
  while (id < run.drag.size() && std::llround(run.drag[id].time / kDt) <= done) ++id;
  for (std::size_t f = sent; f < run.frames.size(); ++f) {
    until(run.frames[f].step);
    sink.on(FrameReady{run.frames[f]});
  }
  until(std::numeric_limits<std::int64_t>::max());
  sink.on_finish();
}

void write_run(const fs::path& path, const RunData& run, RunWriterOptions options = {}) {
  RunWriter writer(path, options);
  feed(writer, run, run.frames.size(), true);
}

void expect_frame_eq(const Frame& want, const Frame& got, bool state = true, bool contacts = true) {
  EXPECT_EQ(got.time, want.time);
  EXPECT_EQ(got.step, want.step);
  if (state) {
    EXPECT_EQ(got.position, want.position);
    EXPECT_EQ(got.velocity, want.velocity);
    EXPECT_EQ(got.angle, want.angle);
    EXPECT_EQ(got.angular_velocity, want.angular_velocity);
  }
  if (!contacts) return;
  ASSERT_EQ(got.contacts.size(), want.contacts.size());
  for (std::size_t c = 0; c < want.contacts.size(); ++c) {
    const ContactRecord& a = want.contacts[c];
    const ContactRecord& b = got.contacts[c];
    EXPECT_EQ(b.body_a, a.body_a) << "contact " << c;
    EXPECT_EQ(b.body_b, a.body_b) << "contact " << c;
    EXPECT_EQ(b.normal_force, a.normal_force) << "contact " << c;
    EXPECT_EQ(b.tangential_force, a.tangential_force) << "contact " << c;
    EXPECT_EQ(b.normal[0], a.normal[0]) << "contact " << c;
    EXPECT_EQ(b.normal[1], a.normal[1]) << "contact " << c;
    EXPECT_EQ(b.point[0], a.point[0]) << "contact " << c;
    EXPECT_EQ(b.point[1], a.point[1]) << "contact " << c;
  }
}

void expect_run_eq(const RunData& run, const RunReader& reader, std::size_t frames) {
  const RunInfo& info = reader.info();
  EXPECT_EQ(info.scene_toml, run.info.scene_toml);
  EXPECT_EQ(reader.scene().cell.width, 0.2);
  EXPECT_EQ(reader.scene().cell.height, 0.15);
  EXPECT_EQ(reader.scene().intruder.speed, 0.004);
  EXPECT_EQ(reader.scene().grains.file, "grains.csv");
  EXPECT_EQ(reader.scene().grains.diameters[1], 0.005);  // a default
  // The geometry the analyses use, taken from the stored scene.
  EXPECT_EQ(info.geometry.cell_width, 0.2);
  EXPECT_EQ(info.geometry.cell_height, 0.15);
  EXPECT_EQ(info.geometry.grain_diameters[1], 0.005);
  EXPECT_DOUBLE_EQ(info.geometry.mean_grain_diameter(), 0.0045);
  EXPECT_EQ(info.geometry.intruder_end.x(), reader.scene().intruder.end.x());
  EXPECT_EQ(info.created, run.info.created);
  EXPECT_EQ(info.chainscope_version, CHAINSCOPE_VERSION);
  EXPECT_EQ(info.dt, run.info.dt);
  EXPECT_EQ(info.intruder_floor_friction, run.info.intruder_floor_friction);
  EXPECT_EQ(info.bodies.radius, run.info.bodies.radius);
  EXPECT_EQ(info.bodies.mass, run.info.bodies.mass);
  EXPECT_EQ(info.bodies.kind, run.info.bodies.kind);
  EXPECT_EQ(info.walls.xmin, run.info.walls.xmin);
  EXPECT_EQ(info.walls.xmax, run.info.walls.xmax);
  EXPECT_EQ(info.walls.ymin, run.info.walls.ymin);
  EXPECT_EQ(info.walls.ymax, run.info.walls.ymax);
  ASSERT_EQ(reader.frame_count(), frames);
  std::vector<double> times;
  for (std::size_t f = 0; f < frames; ++f) times.push_back(run.frames[f].time);
  EXPECT_EQ(reader.frame_times(), times);
  for (std::size_t f = 0; f < frames; ++f) {
    SCOPED_TRACE("frame " + std::to_string(f));
    const Frame got = reader.read_frame(f);
    EXPECT_EQ(got.index, f);
    expect_frame_eq(run.frames[f], got);
  }
}

// Records what a sink receives, one line each, for order checks.
struct Recorder : EventSink {
  std::vector<std::string> log;
  std::vector<std::int64_t> frame_steps;
  void on_start(const RunInfo& info) override { log.push_back("start"); }
  void on(const FrameReady& e) override {
    log.push_back("frame " + std::to_string(e.frame.step));
    frame_steps.push_back(e.frame.step);
  }
  void on(const ContactMade& e) override { log.push_back("made " + std::to_string(e.event.step)); }
  void on(const ContactBroken& e) override { log.push_back("broken " + std::to_string(e.event.step)); }
  void on(const DragSampled& e) override { log.push_back("drag " + std::to_string(std::llround(e.sample.time / kDt))); }
  void on_finish() override { log.push_back("finish"); }
};

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Expects `fn` to throw InputError whose message names `path` and contains `phrase`.
template <class Fn>
void expect_input_error(Fn fn, const fs::path& path, const std::string& phrase) {
  try {
    fn();
    ADD_FAILURE() << "no InputError for " << path;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    std::printf("[ message  ] %s\n", msg.c_str());  // the text a user would see
    EXPECT_NE(msg.find(path.string()), std::string::npos) << "message does not name the file: " << msg;
    EXPECT_NE(msg.find(phrase), std::string::npos) << "message lacks '" << phrase << "': " << msg;
  }
}

}  // namespace

TEST_F(RunFileTest, RoundTripKeepsEveryField) {
  const RunData run = make_run(6);
  const fs::path path = dir_ / "run.h5";
  write_run(path, run);
  ASSERT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(dir_ / "run.h5.part"));

  RunReader reader(path);
  EXPECT_TRUE(reader.complete());
  EXPECT_EQ(reader.path(), path);
  expect_run_eq(run, reader, 6);

  const auto drag = reader.read_drag();
  ASSERT_EQ(drag.size(), run.drag.size());
  for (std::size_t i = 0; i < drag.size(); ++i) {
    EXPECT_EQ(drag[i].time, run.drag[i].time);
    EXPECT_EQ(drag[i].force[0], run.drag[i].force[0]);
    EXPECT_EQ(drag[i].force[1], run.drag[i].force[1]);
    EXPECT_EQ(drag[i].force_max, run.drag[i].force_max);
  }
  const auto events = reader.read_events();
  ASSERT_EQ(events.size(), run.events.size());
  for (std::size_t i = 0; i < events.size(); ++i) {
    EXPECT_EQ(events[i].time, run.events[i].time);
    EXPECT_EQ(events[i].step, run.events[i].step);
    EXPECT_EQ(events[i].kind, run.events[i].kind);
    EXPECT_EQ(events[i].body_a, run.events[i].body_a);
    EXPECT_EQ(events[i].body_b, run.events[i].body_b);
  }
  EXPECT_THROW(reader.read_frame(6), std::out_of_range);
}

TEST_F(RunFileTest, LayoutMatchesTheDocumentedOne) {
  const fs::path path = dir_ / "run.h5";
  write_run(path, make_run(3));
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  struct Want { const char* name; H5T_class_t cls; std::size_t size; int rank; };
  const Want wants[] = {
      {"/bodies/radius", H5T_FLOAT, 8, 1},          {"/bodies/mass", H5T_FLOAT, 8, 1},
      {"/bodies/kind", H5T_INTEGER, 1, 1},          {"/frames/time", H5T_FLOAT, 8, 1},
      {"/frames/step", H5T_INTEGER, 8, 1},          {"/frames/position", H5T_FLOAT, 4, 3},
      {"/frames/velocity", H5T_FLOAT, 4, 3},        {"/frames/angle", H5T_FLOAT, 4, 2},
      {"/frames/angular_velocity", H5T_FLOAT, 4, 2}, {"/frames/contact_offset", H5T_INTEGER, 8, 1},
      {"/contacts/body_a", H5T_INTEGER, 4, 1},      {"/contacts/body_b", H5T_INTEGER, 4, 1},
      {"/contacts/normal_force", H5T_FLOAT, 4, 1},  {"/contacts/tangential_force", H5T_FLOAT, 4, 1},
      {"/contacts/normal", H5T_FLOAT, 4, 2},        {"/contacts/point", H5T_FLOAT, 4, 2},
      {"/drag/time", H5T_FLOAT, 8, 1},              {"/drag/force", H5T_FLOAT, 8, 2},
      {"/drag/force_max", H5T_FLOAT, 8, 1},         {"/events/time", H5T_FLOAT, 8, 1},
      {"/events/step", H5T_INTEGER, 8, 1},          {"/events/kind", H5T_INTEGER, 1, 1},
      {"/events/body_a", H5T_INTEGER, 4, 1},        {"/events/body_b", H5T_INTEGER, 4, 1},
  };
  for (const Want& w : wants) {
    SCOPED_TRACE(w.name);
    const hid_t ds = H5Dopen2(f, w.name, H5P_DEFAULT);
    ASSERT_GE(ds, 0);
    const hid_t t = H5Dget_type(ds);
    EXPECT_EQ(H5Tget_class(t), w.cls);
    EXPECT_EQ(H5Tget_size(t), w.size);
    const hid_t s = H5Dget_space(ds);
    EXPECT_EQ(H5Sget_simple_extent_ndims(s), w.rank);
    H5Sclose(s);
    H5Tclose(t);
    H5Dclose(ds);
  }
  // Signedness where docs/run_file.md, section 1, fixes it.
  for (auto [name, sign] : {std::pair{"/contacts/body_a", H5T_SGN_NONE}, std::pair{"/contacts/body_b", H5T_SGN_2},
                            std::pair{"/bodies/kind", H5T_SGN_NONE}, std::pair{"/frames/step", H5T_SGN_2}}) {
    const hid_t ds = H5Dopen2(f, name, H5P_DEFAULT);
    const hid_t t = H5Dget_type(ds);
    EXPECT_EQ(H5Tget_sign(t), sign) << name;
    H5Tclose(t);
    H5Dclose(ds);
  }
  // One frame a chunk, shuffle + deflate.
  {
    const hid_t ds = H5Dopen2(f, "/frames/position", H5P_DEFAULT);
    const hid_t dcpl = H5Dget_create_plist(ds);
    hsize_t chunk[3] = {0, 0, 0};
    ASSERT_EQ(H5Pget_chunk(dcpl, 3, chunk), 3);
    EXPECT_EQ(chunk[0], 1u);
    EXPECT_EQ(chunk[1], 41u);
    EXPECT_EQ(chunk[2], 2u);
    EXPECT_GT(H5Pget_filter_by_id2(dcpl, H5Z_FILTER_SHUFFLE, nullptr, nullptr, nullptr, 0, nullptr, nullptr), -1);
    EXPECT_GT(H5Pget_filter_by_id2(dcpl, H5Z_FILTER_DEFLATE, nullptr, nullptr, nullptr, 0, nullptr, nullptr), -1);
    H5Pclose(dcpl);
    H5Dclose(ds);
  }
  // The finished file has its contacts and events compressed too.
  for (const char* name : {"/contacts/body_a", "/contacts/normal", "/events/time"}) {
    const hid_t ds = H5Dopen2(f, name, H5P_DEFAULT);
    const hid_t dcpl = H5Dget_create_plist(ds);
    EXPECT_GT(H5Pget_filter_by_id2(dcpl, H5Z_FILTER_DEFLATE, nullptr, nullptr, nullptr, 0, nullptr, nullptr), -1)
        << name;
    H5Pclose(dcpl);
    H5Dclose(ds);
  }
  for (const char* attr : {"format", "format_version", "chainscope_version", "scene_toml", "created", "dt",
                           "intruder_floor_friction", "complete"})
    EXPECT_GT(H5Aexists(f, attr), 0) << attr;
  const hid_t walls = H5Gopen2(f, "/walls", H5P_DEFAULT);
  for (const char* attr : {"xmin", "xmax", "ymin", "ymax"}) EXPECT_GT(H5Aexists(walls, attr), 0) << attr;
  H5Gclose(walls);
  int version = 0;
  const hid_t a = H5Aopen(f, "format_version", H5P_DEFAULT);
  const hid_t at = H5Aget_type(a);
  EXPECT_EQ(H5Tget_class(at), H5T_INTEGER);
  H5Aread(a, H5T_NATIVE_INT, &version);
  EXPECT_EQ(version, 1);
  H5Tclose(at);
  H5Aclose(a);
  // contact_offset has F + 1 entries starting at 0.
  const hid_t off = H5Dopen2(f, "/frames/contact_offset", H5P_DEFAULT);
  std::vector<std::int64_t> offsets(4, -1);
  H5Dread(off, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, offsets.data());
  EXPECT_EQ(offsets, (std::vector<std::int64_t>{0, 13, 31, 31}));
  H5Dclose(off);
  H5Fclose(f);
}

TEST_F(RunFileTest, OutputSwitchesKeepEmptyDatasets) {
  const RunData run = make_run(4);
  const fs::path path = dir_ / "run.h5";
  write_run(path, run, RunWriterOptions{false, false, false, {}});
  RunReader reader(path);
  ASSERT_EQ(reader.frame_count(), 4u);
  for (std::size_t f = 0; f < 4; ++f) {
    const Frame fr = reader.read_frame(f);
    EXPECT_EQ(fr.time, run.frames[f].time);
    EXPECT_EQ(fr.step, run.frames[f].step);
    EXPECT_TRUE(fr.position.empty());
    EXPECT_TRUE(fr.contacts.empty());
  }
  EXPECT_TRUE(reader.read_events().empty());
  EXPECT_EQ(reader.read_drag().size(), run.drag.size());

  // Frames off, contacts on: contacts are still stored per frame.
  const fs::path path2 = dir_ / "run2.h5";
  write_run(path2, run, RunWriterOptions{false, true, true, {}});
  RunReader reader2(path2);
  ASSERT_EQ(reader2.frame_count(), 4u);
  for (std::size_t f = 0; f < 4; ++f) expect_frame_eq(run.frames[f], reader2.read_frame(f), false, true);
  EXPECT_EQ(reader2.read_events().size(), run.events.size());
}

TEST_F(RunFileTest, ZeroFramesAndNoContacts) {
  RunData run = make_run(0);
  const fs::path path = dir_ / "run.h5";
  write_run(path, run);
  RunReader reader(path);
  EXPECT_TRUE(reader.complete());
  EXPECT_EQ(reader.frame_count(), 0u);
  EXPECT_TRUE(reader.frame_times().empty());
}

// A file that stores no scene gives the analyses the geometry of its bodies and walls:
// the walls' box, the smallest and largest grain's diameter (not the intruder's), no path.
TEST_F(RunFileTest, GeometryWithoutAStoredSceneComesFromTheBodies) {
  RunData run = make_run(0);
  run.info.scene_toml.clear();
  const fs::path path = dir_ / "run.h5";
  write_run(path, run);
  const RunReader reader(path);
  const RunGeometry& g = reader.info().geometry;
  EXPECT_EQ(g.cell_width, 0.2);
  EXPECT_EQ(g.cell_height, 0.15);
  EXPECT_EQ(g.grain_diameters[0], 0.004);
  EXPECT_EQ(g.grain_diameters[1], 0.005);
  EXPECT_DOUBLE_EQ(g.mean_grain_diameter(), 0.0045);
  EXPECT_EQ(g.intruder_start, g.intruder_end);
  // Bodies without a grain have no grain diameter (the cavity grid then asks for a spacing).
  Bodies intruder_only;
  intruder_only.radius = {0.008};
  intruder_only.mass = {0.0056};
  intruder_only.kind = {static_cast<std::uint8_t>(BodyKind::kIntruder)};
  EXPECT_EQ(geometry_of_bodies(intruder_only, run.info.walls).grain_diameters[1], 0.0);
}

TEST_F(RunFileTest, PartFileUntilFinishThenRename) {
  const fs::path path = dir_ / "run.h5";
  const fs::path part = dir_ / "run.h5.part";
  { std::ofstream(path) << "previous result"; }
  const RunData run = make_run(3);
  {
    RunWriter writer(path);
    EXPECT_EQ(writer.final_path(), path);
    EXPECT_EQ(writer.part_path(), part);
    EXPECT_TRUE(fs::exists(part));
    feed(writer, run, 3, false);
    EXPECT_TRUE(fs::exists(part));
    EXPECT_EQ(read_text(path), "previous result");
    writer.on_finish();
    EXPECT_FALSE(fs::exists(part));
  }
  RunReader reader(path);
  EXPECT_TRUE(reader.complete());
  EXPECT_EQ(reader.frame_count(), 3u);
}

TEST_F(RunFileTest, WriterDestroyedWithoutFinishLeavesReadablePart) {
  const fs::path path = dir_ / "run.h5";
  const fs::path part = dir_ / "run.h5.part";
  { std::ofstream(path) << "previous result"; }
  const RunData run = make_run(4);
  {
    RunWriter writer(path);
    feed(writer, run, 4, false);
    // A blow-up: the simulator throws and the writer is destroyed during unwinding.
  }
  EXPECT_EQ(read_text(path), "previous result");
  ASSERT_TRUE(fs::exists(part));
  RunReader reader(part);
  EXPECT_FALSE(reader.complete());
  expect_run_eq(run, reader, 4);
}

// If the compacted final file cannot be written (here: its name is taken by a folder; in
// practice a full disk), the `.part` itself becomes the result, marked complete.
TEST_F(RunFileTest, FinishFallsBackToThePartFile) {
  const fs::path path = dir_ / "run.h5";
  fs::create_directories(dir_ / "run.h5.part.final");
  const RunData run = make_run(3);
  write_run(path, run);
  EXPECT_FALSE(fs::exists(dir_ / "run.h5.part"));
  RunReader reader(path);
  EXPECT_TRUE(reader.complete());
  expect_run_eq(run, reader, 3);
}

TEST_F(RunFileTest, WriterRejectsBadPathAndBadFrame) {
  expect_input_error([&] { RunWriter w(dir_ / "no_such_folder" / "run.h5"); }, dir_ / "no_such_folder" / "run.h5",
                     "does not exist");
  RunWriter writer(dir_ / "run.h5");
  writer.on_start(make_info(10));
  Frame bad = make_frame(0, 5, 3);  // 5 bodies for 11
  EXPECT_THROW(writer.on(FrameReady{bad}), RuntimeFailure);
}

TEST_F(RunFileTest, ReplayDeliversEventsAndDragBeforeTheirFrame) {
  const RunData run = make_run(10);
  const fs::path path = dir_ / "run.h5";
  write_run(path, run);
  RunReader reader(path);

  // Every frame: the same order as the live stream.
  Recorder live;
  feed(live, run, run.frames.size(), true);
  Recorder all;
  reader.replay(all);
  EXPECT_EQ(all.log, live.log);

  // Stride 3 and a window [t(2), t(8)]: frames 2, 5, 8; all events and drag still delivered.
  Recorder some;
  ReplayOptions opt;
  opt.stride = 3;
  opt.t_begin = run.frames[2].time;
  opt.t_end = run.frames[8].time;
  reader.replay(some, opt);
  EXPECT_EQ(some.frame_steps, (std::vector<std::int64_t>{200, 500, 800}));
  EXPECT_EQ(some.log.front(), "start");
  EXPECT_EQ(some.log.back(), "finish");
  std::size_t made = 0, drag = 0;
  for (std::size_t i = 0; i < some.log.size(); ++i) {
    const std::string& line = some.log[i];
    if (line.rfind("made", 0) == 0 || line.rfind("broken", 0) == 0) ++made;
    if (line.rfind("drag", 0) == 0) ++drag;
  }
  EXPECT_EQ(made, run.events.size());
  EXPECT_EQ(drag, run.drag.size());
  // Before the frame at step S: every event and drag sample up to S, none after.
  for (std::size_t i = 0; i < some.log.size(); ++i) {
    if (some.log[i].rfind("frame ", 0) != 0) continue;
    const std::int64_t s = std::stoll(some.log[i].substr(6));
    for (std::size_t j = 0; j < some.log.size(); ++j) {
      const std::string& line = some.log[j];
      const auto sp = line.find(' ');
      if (sp == std::string::npos || line.rfind("frame", 0) == 0) continue;
      const std::int64_t es = std::stoll(line.substr(sp + 1));
      if (es <= s) EXPECT_LT(j, i) << line << " should come before frame " << s;
      else EXPECT_GT(j, i) << line << " should come after frame " << s;
    }
  }
  // The first delivered frame has the events of the skipped frames 0 and 1 before it.
  const auto first_frame = std::find(some.log.begin(), some.log.end(), "frame 200");
  EXPECT_NE(std::find(some.log.begin(), first_frame, "made 1"), first_frame);
}

TEST_F(RunFileTest, MissingFileIsInputError) {
  const fs::path path = dir_ / "absent.h5";
  expect_input_error([&] { RunReader r(path); }, path, "no such file");
}

TEST_F(RunFileTest, TextFileIsInputError) {
  const fs::path path = dir_ / "notes.h5";
  { std::ofstream(path) << "time,fx,fy\n0,1,2\n"; }
  expect_input_error([&] { RunReader r(path); }, path, "not an HDF5 file");
}

TEST_F(RunFileTest, ForeignHdf5IsInputError) {
  const fs::path path = dir_ / "foreign.h5";
  {
    const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const hsize_t n = 4;
    const hid_t s = H5Screate_simple(1, &n, nullptr);
    const hid_t d = H5Dcreate2(f, "data", H5T_IEEE_F64LE, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const double v[4] = {1, 2, 3, 4};
    H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v);
    H5Dclose(d);
    H5Sclose(s);
    H5Fclose(f);
  }
  expect_input_error([&] { RunReader r(path); }, path, "not a chainscope run file");
}

namespace {
// Opens a finished run file and lets `edit` change it with the HDF5 API.
template <class Edit>
void edit_file(const fs::path& path, Edit edit) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  edit(f);
  H5Fclose(f);
}
}  // namespace

TEST_F(RunFileTest, OtherFormatNameIsInputError) {
  const fs::path path = dir_ / "run.h5";
  write_run(path, make_run(2));
  edit_file(path, [](hid_t f) {
    H5Adelete(f, "format");
    const hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, 9);
    const hid_t s = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(f, "format", t, s, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, t, "other-fmt");
    H5Aclose(a);
    H5Sclose(s);
    H5Tclose(t);
  });
  expect_input_error([&] { RunReader r(path); }, path, "not a chainscope run file");
}

TEST_F(RunFileTest, WrongFormatVersionIsInputError) {
  const fs::path path = dir_ / "run.h5";
  write_run(path, make_run(2));
  edit_file(path, [](hid_t f) {
    const hid_t a = H5Aopen(f, "format_version", H5P_DEFAULT);
    const int v = 2;
    H5Awrite(a, H5T_NATIVE_INT, &v);
    H5Aclose(a);
  });
  expect_input_error([&] { RunReader r(path); }, path, "format_version 2, this chainscope reads version 1");
}

// A string attribute holding an array of strings (fixed or variable length) is refused
// before it is read: reading it into one string would write past it.
TEST_F(RunFileTest, StringAttributeHoldingAnArrayIsInputError) {
  for (const bool variable : {false, true}) {
    SCOPED_TRACE(variable ? "variable-length strings" : "fixed-length strings");
    const fs::path path = dir_ / (variable ? "vlen.h5" : "fixed.h5");
    write_run(path, make_run(2));
    edit_file(path, [&](hid_t f) {
      H5Adelete(f, "format");
      const hid_t t = H5Tcopy(H5T_C_S1);
      const hsize_t n = 2;
      const hid_t s = H5Screate_simple(1, &n, nullptr);
      if (variable) {
        H5Tset_size(t, H5T_VARIABLE);
        const char* v[2] = {"chainscope-run", "chainscope-run"};
        const hid_t a = H5Acreate2(f, "format", t, s, H5P_DEFAULT, H5P_DEFAULT);
        H5Awrite(a, t, v);
        H5Aclose(a);
      } else {
        H5Tset_size(t, 14);
        const hid_t a = H5Acreate2(f, "format", t, s, H5P_DEFAULT, H5P_DEFAULT);
        H5Awrite(a, t, "chainscope-runchainscope-run");
        H5Aclose(a);
      }
      H5Sclose(s);
      H5Tclose(t);
    });
    expect_input_error([&] { RunReader r(path); }, path, "attribute 'format' is not a single string");
  }
}

TEST_F(RunFileTest, MissingDatasetIsInputError) {
  const fs::path path = dir_ / "run.h5";
  write_run(path, make_run(2));
  edit_file(path, [](hid_t f) { H5Ldelete(f, "/contacts/point", H5P_DEFAULT); });
  expect_input_error([&] { RunReader r(path); }, path, "missing dataset /contacts/point");
}

TEST_F(RunFileTest, InconsistentSizesAreInputError) {
  const fs::path path = dir_ / "run.h5";
  write_run(path, make_run(3));
  edit_file(path, [](hid_t f) {
    const hid_t d = H5Dopen2(f, "/frames/time", H5P_DEFAULT);
    const hsize_t n = 2;
    H5Dset_extent(d, &n);
    H5Dclose(d);
  });
  expect_input_error([&] { RunReader r(path); }, path, "inconsistent sizes");
}

TEST_F(RunFileTest, TruncatedFileIsInputError) {
  const fs::path path = dir_ / "run.h5";
  write_run(path, make_run(8, 400));
  const fs::path cut = dir_ / "cut.h5";
  fs::copy_file(path, cut);
  fs::resize_file(cut, fs::file_size(path) / 2);
  expect_input_error([&] { RunReader r(cut); }, cut, "truncated");
}

// A damaged superblock (its checksum fails) is refused at once: the SWMR retry of the open
// must not wait on HDF5's metadata read attempts, whose sleeps double each time.
TEST_F(RunFileTest, DamagedSuperblockFailsPromptly) {
  const fs::path path = dir_ / "run.h5";
  write_run(path, make_run(2));
  {
    std::fstream f(path, std::ios::binary | std::ios::in | std::ios::out);
    char version = 0;
    f.seekg(8);
    f.get(version);
    ASSERT_GE(version, 2) << "expected a superblock with a checksum (version 2 or 3)";
    f.seekp(47);  // last byte of the superblock's checksum (48-byte superblock, 8-byte addresses)
    f.put('\x5a');
  }
  const auto start = std::chrono::steady_clock::now();
  expect_input_error([&] { RunReader r(path); }, path, "damaged");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
}

// A writer killed with SIGKILL after K frames leaves `.part` readable with exactly K frames.
TEST_F(RunFileTest, KilledWriterLeavesKFramesReadable) {
  constexpr std::size_t kFrames = 5;
  const RunData run = make_run(kFrames + 3, 2000);
  const fs::path path = dir_ / "run.h5";
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // In the child: write K frames (each flushed), then die without any cleanup.
    try {
      RunWriter* writer = new RunWriter(path);  // never destroyed: a kill runs no destructor
      feed(*writer, run, kFrames, false);
      // Events and drag after the last frame are only buffered; they must not matter.
      ContactEvent late;
      late.step = 999999;
      writer->on(ContactMade{late});
    } catch (...) {
      _exit(3);
    }
    kill(getpid(), SIGKILL);
    _exit(4);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status)) << "child exited with " << WEXITSTATUS(status);
  ASSERT_EQ(WTERMSIG(status), SIGKILL);
  EXPECT_FALSE(fs::exists(path));
  const fs::path part = dir_ / "run.h5.part";
  ASSERT_TRUE(fs::exists(part));

  RunReader reader(part);
  EXPECT_FALSE(reader.complete());
  expect_run_eq(run, reader, kFrames);
  // Drag samples and events up to the last frame are there.
  const std::int64_t last_step = run.frames[kFrames - 1].step;
  std::size_t want_events = 0, want_drag = 0;
  for (const auto& e : run.events) want_events += e.step <= last_step;
  for (const auto& d : run.drag) want_drag += d.time <= run.frames[kFrames - 1].time + 0.5 * kDt;
  EXPECT_EQ(reader.read_events().size(), want_events);
  EXPECT_EQ(reader.read_drag().size(), want_drag);
  Recorder rec;
  reader.replay(rec);
  EXPECT_EQ(rec.frame_steps.size(), kFrames);
}

// One writer per run file (sim/io/part_lock.hpp): a second writer of the same `.part` is
// refused and the first one's file comes out whole.
TEST_F(RunFileTest, SecondWriterOfTheSameFileIsRefused) {
  const fs::path path = dir_ / "run.h5";
  const RunData run = make_run(3);
  {
    RunWriter first(path);
    feed(first, run, 2, false);
    expect_input_error([&] { RunWriter second(path); }, dir_ / "run.h5.part", "another chainscope");
    feed_rest(first, run, 2);
  }
  RunReader reader(path);
  EXPECT_TRUE(reader.complete());
  expect_run_eq(run, reader, 3);
  EXPECT_EQ(reader.read_events().size(), run.events.size());
  EXPECT_EQ(reader.read_drag().size(), run.drag.size());
}

// A `.part` that holds data was left by a run that did not finish: it is not overwritten.
TEST_F(RunFileTest, PartLeftByAnUnfinishedRunIsNotOverwritten) {
  const fs::path path = dir_ / "run.h5";
  const fs::path part = dir_ / "run.h5.part";
  { RunWriter killed(path); feed(killed, make_run(2), 2, false); }
  ASSERT_TRUE(fs::exists(part));
  const auto size = fs::file_size(part);
  expect_input_error([&] { RunWriter again(path); }, part, "did not finish");
  EXPECT_EQ(fs::file_size(part), size);
  RunReader reader(part);
  EXPECT_EQ(reader.frame_count(), 2u);
}

// A writer that never started (the run failed before its first event) leaves nothing.
TEST_F(RunFileTest, WriterThatNeverStartedLeavesNoPart) {
  { RunWriter unused(dir_ / "run.h5"); }
  EXPECT_FALSE(fs::exists(dir_ / "run.h5.part"));
  EXPECT_FALSE(fs::exists(dir_ / "run.h5"));
}

// Every value a command reads is checked as it is read (docs/run_file.md): a contact with
// a body the file does not have, a position that is not finite, an event or a drag sample
// out of order are InputError naming the dataset and row.
TEST_F(RunFileTest, DamagedValuesAreInputErrorWhenRead) {
  const fs::path path = dir_ / "run.h5";
  RunData run = make_run(3);
  run.frames[0].contacts[4].body_a = 4000000000u;
  run.frames[1].position[7] = std::numeric_limits<float>::quiet_NaN();
  write_run(path, run);
  RunReader reader(path);
  expect_input_error([&] { reader.read_frame(0); }, path, "/contacts/body_a");
  expect_input_error([&] { reader.read_frame(1); }, path, "/frames/position");
  EXPECT_NO_THROW(reader.read_frame(2));
}

TEST_F(RunFileTest, DamagedEventsAndDragAreInputErrorInACompleteFile) {
  const fs::path path = dir_ / "run.h5";
  RunData run = make_run(3);
  run.events[2].body_b = 99999;
  run.drag[3].force[1] = std::numeric_limits<double>::infinity();
  write_run(path, run);
  RunReader reader(path);
  expect_input_error([&] { reader.read_events(); }, path, "/events[2]");
  expect_input_error([&] { reader.read_drag(); }, path, "/drag[3]");
}

// In a `.part` rows that were not all written (a write that failed halfway reads back as
// zeros) end what is read: every complete frame, event and sample before them is kept.
TEST_F(RunFileTest, UnwrittenTailOfAPartIsLeftOut) {
  const fs::path path = dir_ / "run.h5";
  const RunData run = make_run(5);
  { RunWriter writer(path); feed(writer, run, 5, false); }
  const fs::path part = dir_ / "run.h5.part";
  edit_file(part, [](hid_t f) {
    const auto zero_last = [&](const char* name, hid_t type, std::size_t bytes) {
      const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
      const hid_t space = H5Dget_space(d);
      hsize_t n = 0;
      H5Sget_simple_extent_dims(space, &n, nullptr);
      const hsize_t start = n - 1, count = 1;
      H5Sselect_hyperslab(space, H5S_SELECT_SET, &start, nullptr, &count, nullptr);
      const hid_t mem = H5Screate_simple(1, &count, nullptr);
      std::vector<unsigned char> zeros(bytes, 0);
      H5Dwrite(d, type, mem, space, H5P_DEFAULT, zeros.data());
      H5Sclose(mem);
      H5Sclose(space);
      H5Dclose(d);
    };
    zero_last("/frames/step", H5T_NATIVE_INT64, 8);
    zero_last("/events/kind", H5T_NATIVE_UINT8, 1);
  });
  RunReader reader(part);
  EXPECT_EQ(reader.frame_count(), 4u);
  const std::int64_t last_step = run.frames[4].step;
  std::size_t events = 0;
  for (const auto& e : run.events) events += e.step <= last_step;
  EXPECT_EQ(reader.read_events().size(), events - 1);
}
