// libFuzzer target: the run-file reader (sim/io/run_reader.hpp, docs/run_file.md, sections 2 and
// 3), as `chainscope info|fabric|drag|render|track-chains RUN.h5` call it: open a file holding
// the input bytes, then read everything the reader offers (info, frame index, every frame,
// drag samples, contact events, a replay).
//
// InputError is the documented answer to a bad file; any other exception, a crash or a
// sanitizer report is a finding, and so is an HDF5 object the reader leaves open. HDF5
// itself is not instrumented (docs/fuzzing.md, section 3).
#include <hdf5.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "sim/model/errors.hpp"
#include "sim/model/event_sink.hpp"
#include "sim/io/run_reader.hpp"

namespace {

// Frames read one by one and replayed, at most: a damaged file may claim many frames.
constexpr std::size_t kMaxFrames = 64;

struct ScratchFile {
  std::filesystem::path path = std::filesystem::temp_directory_path() /
                               ("chainscope_fuzz_run_" + std::to_string(::getpid()) + ".h5");
  ~ScratchFile() {
    std::error_code ec;
    std::filesystem::remove(path, ec);
  }
};

struct CountingSink : chainscope::sim::EventSink {
  std::size_t n = 0;
  void on(const chainscope::sim::FrameReady&) override { ++n; }
  void on(const chainscope::sim::ContactMade&) override { ++n; }
  void on(const chainscope::sim::ContactBroken&) override { ++n; }
  void on(const chainscope::sim::DragSampled&) override { ++n; }
};

void read_everything(const std::filesystem::path& path) {
  using namespace chainscope::sim;
  const RunReader reader(path);
  (void)reader.info();
  (void)reader.complete();
  (void)reader.stored_output();
  const std::size_t frames = reader.frame_count();
  const auto times = reader.frame_times();
  const auto offsets = reader.contact_offsets();
  if (times.size() != frames || offsets.size() != frames + 1) {
    std::fprintf(stderr, "%zu frames but %zu times and %zu contact offsets\n", frames, times.size(), offsets.size());
    std::abort();
  }
  for (std::size_t f = 0; f < frames && f < kMaxFrames; ++f) {
    const Frame fr = reader.read_frame(f);
    if (fr.contacts.size() != static_cast<std::size_t>(offsets[f + 1] - offsets[f])) {
      std::fprintf(stderr, "frame %zu has %zu contacts, its offsets say %lld\n", f, fr.contacts.size(),
                   static_cast<long long>(offsets[f + 1] - offsets[f]));
      std::abort();
    }
  }
  (void)reader.read_drag();
  (void)reader.read_events();
  if (frames <= kMaxFrames) {
    CountingSink sink;
    reader.replay(sink);
  }
}

}  // namespace

// HDF5 allocates what a damaged file's metadata says and gives up when malloc returns null,
// as glibc's does for an impossible size: let ASan's malloc return null too (a throwing
// `new` in the project still aborts, so a huge allocation of ours stays a finding).
extern "C" const char* __asan_default_options() { return "allocator_may_return_null=1"; }
// HDF5 1.10 leaks on some error paths of a damaged file; leaks of our own HDF5 objects are
// caught by the open-object count below, so leaks that pass through HDF5 are not reported.
extern "C" const char* __lsan_default_suppressions() { return "leak:libhdf5\n"; }

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static ScratchFile scratch;
  {
    std::ofstream out(scratch.path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out) std::abort();  // the fuzzer's own scratch file, not the reader
  }
  try {
    read_everything(scratch.path);
  } catch (const chainscope::sim::InputError&) {
  }
  if (const ssize_t open = H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL); open != 0) {
    std::fprintf(stderr, "the run reader left %zd HDF5 objects open\n", open);
    std::abort();
  }
  return 0;
}
