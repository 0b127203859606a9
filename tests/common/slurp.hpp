// The whole content of a file as bytes (empty if it cannot be read): what the tests compare
// and search in report files, run files and captured output.
#pragma once
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace chainscope::test {

inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace chainscope::test
