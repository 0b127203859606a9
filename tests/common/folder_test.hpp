// A fresh scratch folder per test: <temp>/chainscope_<suite>_<test>_<pid>, emptied before the
// test and removed after it (kept when the test failed, for a look).
#pragma once
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace chainscope::testing {

// The current test's folder, made empty.
inline std::filesystem::path fresh_test_folder() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = "chainscope_";
  name += info->test_suite_name();
  name += '_';
  name += info->name();
  name += '_';
  name += std::to_string(::getpid());
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

class FolderTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = fresh_test_folder(); }
  void TearDown() override {
    if (!HasFailure()) std::filesystem::remove_all(dir_);
  }
  std::filesystem::path dir_;
};

}  // namespace chainscope::testing
