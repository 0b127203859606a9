// libFuzzer target: the grain-file reader (sim/io/grain_file.hpp, docs/scene.md, section 4), as a
// run with grains.file calls it: read_grain_file on a file holding the input bytes.
//
// InputError is the documented answer to a bad file; any other exception, a crash or a
// sanitizer report is a finding, and so is a result that breaks the documented contract
// (no grains, a radius <= 0, a value that is not finite, a line list of another length).
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "sim/model/errors.hpp"
#include "sim/io/grain_file.hpp"

namespace {

// One scratch file per fuzzing process, removed at exit.
struct ScratchFile {
  std::filesystem::path path = std::filesystem::temp_directory_path() /
                               ("chainscope_fuzz_grains_" + std::to_string(::getpid()) + ".csv");
  ~ScratchFile() {
    std::error_code ec;
    std::filesystem::remove(path, ec);
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace chainscope::sim;
  static ScratchFile scratch;
  {
    std::ofstream out(scratch.path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out) std::abort();  // the fuzzer's own scratch file, not the reader
  }
  std::vector<int> lines;
  std::vector<GrainInit> grains;
  try {
    grains = read_grain_file(scratch.path, &lines);
  } catch (const InputError&) {
    return 0;
  }
  if (grains.empty() || lines.size() != grains.size()) {
    std::fprintf(stderr, "read_grain_file returned %zu grains and %zu line numbers\n", grains.size(), lines.size());
    std::abort();
  }
  for (const auto& g : grains) {
    if (!(g.r > 0) || !std::isfinite(g.x) || !std::isfinite(g.y) || !std::isfinite(g.r) || !std::isfinite(g.vx) ||
        !std::isfinite(g.vy) || !std::isfinite(g.omega)) {
      std::fprintf(stderr, "read_grain_file accepted a grain %g,%g,%g,%g,%g,%g\n", g.x, g.y, g.r, g.vx, g.vy, g.omega);
      std::abort();
    }
  }
  return 0;
}
