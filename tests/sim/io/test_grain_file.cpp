// Grain CSV (grains.file): parsing by header name, optional columns, every error naming the
// file and line, and a bit-exact write/read round trip.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>

#include "common/folder_test.hpp"
#include "sim/model/errors.hpp"
#include "sim/io/grain_file.hpp"

namespace chainscope::sim {
namespace {

namespace fs = std::filesystem;

class GrainFile : public chainscope::testing::FolderTest {
 protected:
  fs::path write(const std::string& text, const std::string& name = "grains.csv") const {
    const auto p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

  // Expects read_grain_file to throw an InputError containing each of `parts` and the file name.
  void expect_error(const std::string& text, std::initializer_list<std::string> parts) const {
    const auto p = write(text, "bad.csv");
    try {
      (void)read_grain_file(p);
      ADD_FAILURE() << "no InputError for:\n" << text;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("bad.csv"), std::string::npos) << what;
      for (const auto& part : parts) EXPECT_NE(what.find(part), std::string::npos) << "`" << part << "` not in: " << what;
    }
  }

};

TEST_F(GrainFile, RequiredColumnsOnlyLeaveVelocitiesAtZero) {
  const auto grains = read_grain_file(write("x,y,r\n0.01,-0.02,0.002\n-0.5e-2,3e-3,0.0025\n"));
  ASSERT_EQ(grains.size(), 2u);
  EXPECT_EQ(grains[0].x, 0.01);
  EXPECT_EQ(grains[0].y, -0.02);
  EXPECT_EQ(grains[0].r, 0.002);
  EXPECT_EQ(grains[1].x, -0.005);
  EXPECT_EQ(grains[1].y, 0.003);
  EXPECT_EQ(grains[1].r, 0.0025);
  for (const auto& g : grains) {
    EXPECT_EQ(g.vx, 0.0);
    EXPECT_EQ(g.vy, 0.0);
    EXPECT_EQ(g.omega, 0.0);
  }
}

TEST_F(GrainFile, ColumnsAreFoundByNameInAnyOrder) {
  // Spaces, CRLF line ends, comments and blank lines are tolerated.
  const auto grains = read_grain_file(
      write("# two grains about to collide\r\n omega , r, vy ,x,y,vx\r\n\r\n1.5,0.002,0,-0.01,0,0.1\r\n"
            "# the second one\n-2,0.002,+0.25,0.01,0,-0.1\n"));
  ASSERT_EQ(grains.size(), 2u);
  EXPECT_EQ(grains[0].x, -0.01);
  EXPECT_EQ(grains[0].y, 0.0);
  EXPECT_EQ(grains[0].r, 0.002);
  EXPECT_EQ(grains[0].vx, 0.1);
  EXPECT_EQ(grains[0].vy, 0.0);
  EXPECT_EQ(grains[0].omega, 1.5);
  EXPECT_EQ(grains[1].vx, -0.1);
  EXPECT_EQ(grains[1].vy, 0.25);
  EXPECT_EQ(grains[1].omega, -2.0);
}

TEST_F(GrainFile, WriteThenReadIsBitExact) {
  const std::vector<GrainInit> grains{{0.1 + 0.2, -1.0 / 3.0, 0.0025, 1e-300, -7.5e-5, 3.141592653589793},
                                      {-0.19999999999999998, 0.0, 2.0 / 900.0, 0.0, 0.0, -0.0},
                                      {1e-17, 123456.789, 1e-3, -2.5, 4.9406564584124654e-324, 1e300}};
  const auto p = dir_ / "out.csv";
  write_grain_file(p, grains);
  std::ifstream in(p);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "x,y,r,vx,vy,omega");
  const auto back = read_grain_file(p);
  ASSERT_EQ(back.size(), grains.size());
  for (std::size_t i = 0; i < grains.size(); ++i) {
    EXPECT_EQ(back[i].x, grains[i].x);
    EXPECT_EQ(back[i].y, grains[i].y);
    EXPECT_EQ(back[i].r, grains[i].r);
    EXPECT_EQ(back[i].vx, grains[i].vx);
    EXPECT_EQ(back[i].vy, grains[i].vy);
    EXPECT_EQ(back[i].omega, grains[i].omega);
  }
}

TEST_F(GrainFile, WriteToAnUnwritablePathIsAnInputError) {
  EXPECT_THROW(write_grain_file(dir_ / "no_such_folder" / "out.csv", {{0, 0, 0.001}}), InputError);
}

TEST_F(GrainFile, MissingFileNamesTheFile) {
  try {
    (void)read_grain_file(dir_ / "missing.csv");
    FAIL() << "no error for a missing grain file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.csv"), std::string::npos) << e.what();
  }
}

TEST_F(GrainFile, NonNumericValueNamesLineColumnAndValue) {
  expect_error("x,y,r\n0,0,0.002\n0,abc,0.002\n", {"bad.csv:3:", "`y`", "abc"});
  expect_error("x,y,r\n0,0,0.002x\n", {"bad.csv:2:", "`r`", "0.002x"});
  expect_error("x,y,r\n0,,0.002\n", {"bad.csv:2:", "`y`"});
  expect_error("x,y,r\nnan,0,0.002\n", {"bad.csv:2:", "`x`", "nan"});
}

TEST_F(GrainFile, NonPositiveRadiusIsAnError) {
  expect_error("x,y,r\n0,0,0.002\n0.01,0,0\n", {"bad.csv:3:", "r = 0", "> 0"});
  expect_error("x,y,r\n0,0,-0.002\n", {"bad.csv:2:", "r = -0.002"});
}

TEST_F(GrainFile, WrongColumnCountIsAnError) {
  expect_error("x,y,r\n0,0\n", {"bad.csv:2:", "2 values", "3 columns"});
  expect_error("x,y,r,vx\n0,0,0.002,0,5\n", {"bad.csv:2:", "5 values", "4 columns"});
}

TEST_F(GrainFile, HeaderProblemsAreErrors) {
  expect_error("x,y,r,omgea\n0,0,0.002,1\n", {"bad.csv:1:", "unknown column `omgea`"});
  expect_error("x,y,r,mass,id\n0,0,0.002,1,2\n", {"bad.csv:1:", "`mass`", "`id`"});
  expect_error("x,y\n0,0\n", {"bad.csv:1:", "no column `r`"});
  expect_error("x,y,r,x\n0,0,0.002,0\n", {"bad.csv:1:", "`x` appears twice"});
  expect_error("0,0,0.002\n", {"bad.csv:1:", "header"});
}

TEST_F(GrainFile, NoGrainsIsAnError) {
  expect_error("x,y,r\n", {"no grains"});
  expect_error("", {"empty"});
  expect_error("# only a comment\n\n", {"empty"});
}

}  // namespace
}  // namespace chainscope::sim
