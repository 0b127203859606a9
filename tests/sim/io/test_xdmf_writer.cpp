// The XDMF file beside a finished run file (sim/io/xdmf_writer.hpp): every hyperslab it
// names lies inside a dataset of the stated shape, frame by frame the counts are those of
// the run, and the datasets it needs (/bodies/id, /contacts/line, /contacts/network) hold
// what docs/run_file.md says. ParaView itself reads it in tests/apps/test_paraview.cpp.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "common/folder_test.hpp"
#include "sim/io/run_writer.hpp"
#include "sim/io/xdmf_writer.hpp"

#if __has_include(<hdf5.h>)
#include <hdf5.h>
#else
#include <hdf5/serial/hdf5.h>
#endif

namespace fs = std::filesystem;
using namespace chainscope::sim;

namespace {

using XdmfWriterTest = chainscope::testing::FolderTest;

constexpr std::size_t kBodies = 6;

RunInfo info() {
  RunInfo i;
  i.scene_toml = "[cell]\nwidth = 0.1\nheight = 0.1\n";
  i.dt = 1e-5;
  for (std::size_t b = 0; b < kBodies; ++b) {
    i.bodies.radius.push_back(0.002 + 0.0001 * b);
    i.bodies.mass.push_back(1e-4);
    i.bodies.kind.push_back(b + 1 == kBodies ? 1 : 0);
  }
  i.walls = {-0.05, 0.05, -0.05, 0.05};
  return i;
}

// Frame f: contacts (0,1), (1,2), ... f + 1 of them, every third one with the left wall.
Frame frame(std::size_t f) {
  Frame fr;
  fr.index = f;
  fr.step = static_cast<std::int64_t>(10 * f);
  fr.time = 1e-4 * static_cast<double>(f) + 1.0 / 3.0;  // not a short decimal
  for (std::size_t b = 0; b < kBodies; ++b) {
    fr.position.insert(fr.position.end(), {0.01f * b, -0.003f * f});
    fr.velocity.insert(fr.velocity.end(), {0.1f * f, 0.2f * b});
    fr.angle.push_back(0.5f * b);
    fr.angular_velocity.push_back(-1.0f * b);
  }
  for (std::size_t c = 0; c <= f; ++c) {
    ContactRecord r;
    r.body_a = static_cast<std::uint32_t>(c % kBodies);
    r.body_b = c % 3 == 2 ? kWallLeft : static_cast<std::int32_t>((c + 1) % kBodies);
    r.normal_force = 0.25f * static_cast<float>(c + 1);
    fr.contacts.push_back(r);
  }
  return fr;
}

void write(const fs::path& path, std::size_t frames, RunWriterOptions options = {}) {
  RunWriter w(path, options);
  w.on_start(info());
  for (std::size_t f = 0; f < frames; ++f) {
    const Frame fr = frame(f);
    w.on(FrameReady{fr});
  }
  w.on_finish();
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::size_t> numbers(const std::string& text) {
  std::vector<std::size_t> v;
  std::istringstream in(text);
  for (std::size_t x; in >> x;) v.push_back(x);
  return v;
}

std::vector<hsize_t> shape_of(hid_t file, const std::string& dataset) {
  const hid_t ds = H5Dopen2(file, dataset.c_str(), H5P_DEFAULT);
  if (ds < 0) return {};
  const hid_t sp = H5Dget_space(ds);
  std::vector<hsize_t> d(static_cast<std::size_t>(H5Sget_simple_extent_ndims(sp)));
  H5Sget_simple_extent_dims(sp, d.data(), nullptr);
  H5Sclose(sp);
  H5Dclose(ds);
  return d;
}

template <class T>
std::vector<T> read_all(hid_t file, const char* dataset, hid_t mem_type, std::size_t n) {
  std::vector<T> v(n);
  const hid_t ds = H5Dopen2(file, dataset, H5P_DEFAULT);
  EXPECT_GE(ds, 0) << dataset;
  if (n > 0) {
    EXPECT_GE(H5Dread(ds, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0) << dataset;
  }
  H5Dclose(ds);
  return v;
}

}  // namespace

TEST(XdmfPath, ReplacesTheExtensionAndNeverNamesTheRunFile) {
  EXPECT_EQ(xdmf_path("runs/a/run.h5"), fs::path("runs/a/run.xmf"));
  EXPECT_EQ(xdmf_path("run"), fs::path("run.xmf"));
  EXPECT_EQ(xdmf_path("odd.xmf"), fs::path("odd.xmf.xmf"));
}

TEST_F(XdmfWriterTest, EveryHyperslabLiesInADatasetOfTheStatedShape) {
  constexpr std::size_t F = 5;
  const fs::path run = dir_ / "run.h5";
  write(run, F);
  const std::string xml = slurp(dir_ / "run.xmf");
  ASSERT_FALSE(xml.empty());
  EXPECT_FALSE(fs::exists(dir_ / "run.xmf.part"));
  const hid_t file = H5Fopen(run.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);

  // <DataItem Dimensions="D" ...>run.h5:/ds|START:STRIDE:COUNT:DIMS</DataItem>
  const std::regex slab(R"re(<DataItem Dimensions="([0-9 ]+)"[^>]*>run\.h5:(/[a-z_/]+)\|([0-9 ]+):([0-9 ]+):([0-9 ]+):([0-9 ]+)</DataItem>)re");
  std::size_t slabs = 0;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), slab); it != std::sregex_iterator(); ++it, ++slabs) {
    const auto& m = *it;
    SCOPED_TRACE(m.str());
    const auto dims = numbers(m[6]), start = numbers(m[3]), stride = numbers(m[4]), count = numbers(m[5]);
    const auto shape = shape_of(file, m[2]);
    ASSERT_EQ(shape.size(), dims.size());
    for (std::size_t k = 0; k < dims.size(); ++k) {
      EXPECT_EQ(shape[k], dims[k]);
      EXPECT_EQ(stride[k], 1u);
      EXPECT_LE(start[k] + count[k], dims[k]);
    }
    std::size_t items = 1, selected = 1;
    for (const auto d : numbers(m[1])) items *= d;
    for (const auto c : count) selected *= c;
    EXPECT_EQ(items, selected);
  }
  // Bodies: position, velocity, angular velocity, angle; contacts: line, position, two forces, network.
  EXPECT_EQ(slabs, F * (4 + 5));

  // Whole datasets: /bodies/* of B rows.
  const std::regex whole(R"re(<DataItem Dimensions="([0-9]+)"[^>]*>run\.h5:(/bodies/[a-z]+)</DataItem>)re");
  std::size_t wholes = 0;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), whole); it != std::sregex_iterator(); ++it, ++wholes)
    EXPECT_EQ(shape_of(file, (*it)[2]), std::vector<hsize_t>{std::stoul((*it)[1])}) << (*it).str();
  EXPECT_EQ(wholes, F * 3);  // id, radius, kind

  // One time step per frame in each series, at the frame's time to the last bit.
  const std::regex time(R"re(<Time Value="([^"]+)"/>)re");
  std::vector<double> times;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), time); it != std::sregex_iterator(); ++it)
    times.push_back(std::stod((*it)[1]));
  ASSERT_EQ(times.size(), 2 * F);
  for (std::size_t f = 0; f < F; ++f) {
    EXPECT_EQ(times[f], frame(f).time);
    EXPECT_EQ(times[F + f], frame(f).time);
  }
  // Frame f has f + 1 lines.
  const std::regex lines(R"re(TopologyType="Polyline" NumberOfElements="([0-9]+)")re");
  std::size_t f = 0;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), lines); it != std::sregex_iterator(); ++it, ++f)
    EXPECT_EQ(std::stoul((*it)[1]), f + 1);
  EXPECT_EQ(f, F);
  H5Fclose(file);
}

TEST_F(XdmfWriterTest, LineIdAndNetworkHoldWhatTheLayoutSays) {
  constexpr std::size_t F = 4;
  const fs::path classified = dir_ / "classified.h5", plain = dir_ / "plain.h5";
  RunWriterOptions o;
  // A stand-in rule: contact i of a frame is bearing when i is even.
  o.networks = [](std::span<const ContactRecord> contacts, std::vector<std::uint8_t>& net) {
    net.resize(contacts.size());
    for (std::size_t i = 0; i < contacts.size(); ++i) net[i] = i % 2 == 0 ? 1 : 2;
  };
  write(classified, F, o);
  write(plain, F);
  std::vector<std::int32_t> want_line;
  std::vector<std::uint8_t> want_network;
  for (std::size_t f = 0; f < F; ++f) {
    const Frame fr = frame(f);
    for (std::size_t i = 0; i < fr.contacts.size(); ++i) {
      const ContactRecord& c = fr.contacts[i];
      want_line.push_back(static_cast<std::int32_t>(c.body_a));
      want_line.push_back(c.body_b >= 0 ? c.body_b : static_cast<std::int32_t>(c.body_a));
      want_network.push_back(i % 2 == 0 ? 1 : 2);
    }
  }
  const std::size_t M = want_network.size();
  const hid_t a = H5Fopen(classified.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t b = H5Fopen(plain.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(a, 0);
  ASSERT_GE(b, 0);
  EXPECT_EQ(shape_of(a, "/contacts/line"), (std::vector<hsize_t>{M, 2}));
  EXPECT_EQ(read_all<std::int32_t>(a, "/contacts/line", H5T_NATIVE_INT32, 2 * M), want_line);
  EXPECT_EQ(read_all<std::uint8_t>(a, "/contacts/network", H5T_NATIVE_UINT8, M), want_network);
  EXPECT_EQ(read_all<std::uint8_t>(b, "/contacts/network", H5T_NATIVE_UINT8, M), std::vector<std::uint8_t>(M, 0));
  EXPECT_EQ(read_all<std::uint32_t>(a, "/bodies/id", H5T_NATIVE_UINT32, kBodies),
            (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5}));
  H5Fclose(a);
  H5Fclose(b);
}

TEST_F(XdmfWriterTest, NoPositionsNoXdmfAndAStaleOneIsRemoved) {
  { std::ofstream(dir_ / "run.xmf") << "from an earlier run of this name"; }
  write(dir_ / "run.h5", 3, RunWriterOptions{false, true, true, {}});
  EXPECT_TRUE(fs::exists(dir_ / "run.h5"));
  EXPECT_FALSE(fs::exists(dir_ / "run.xmf"));
}

TEST_F(XdmfWriterTest, NoContactsGivesBodiesOnly) {
  write(dir_ / "run.h5", 3, RunWriterOptions{true, false, true, {}});
  const std::string xml = slurp(dir_ / "run.xmf");
  EXPECT_NE(xml.find("Name=\"bodies\""), std::string::npos);
  EXPECT_EQ(xml.find("Name=\"contacts\""), std::string::npos);
}

TEST_F(XdmfWriterTest, AnUnfinishedRunHasNoXdmf) {
  {
    RunWriter w(dir_ / "run.h5");
    w.on_start(info());
    const Frame fr = frame(0);
    w.on(FrameReady{fr});
  }  // destroyed without on_finish: a failed run
  EXPECT_TRUE(fs::exists(dir_ / "run.h5.part"));
  EXPECT_FALSE(fs::exists(dir_ / "run.xmf"));
}
