// A fixture for tests of the built chainscope binary: a scratch folder per test, removed
// afterwards, commands run in it (common/run_chainscope.hpp), and a small scene to run.
#pragma once
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/run_chainscope.hpp"

namespace chainscope::testing {

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("chainscope_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  test::CliResult run(const std::string& args) const { return test::run_chainscope(args, dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // Two grains and the intruder in a 40 mm cell, from a grain file: 0.4 s of travel at
  // 5 cm/s, a frame every 0.01 s. `extra` is appended to the scene file.
  std::string two_grain_scene(const std::string& extra = "") const {
    std::ofstream(dir_ / "grains.csv") << "x,y,r\n0.0,0.01,0.002\n0.005,-0.01,0.0025\n";
    std::ofstream(dir_ / "scene.toml") << "[cell]\nwidth = 0.04\nheight = 0.04\n"
                                          "[grains]\nfile = \"grains.csv\"\n"
                                          "[intruder]\nstart = [-0.01, 0.0]\nend = [0.01, 0.0]\nspeed = 0.05\n"
                                       << extra;
    return path("scene.toml");
  }

  std::filesystem::path dir_;
};

}  // namespace chainscope::testing
