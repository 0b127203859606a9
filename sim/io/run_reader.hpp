// HDF5 run reader (docs/run_file.md, sections 2 and 3). Opens complete files and files left
// by a killed run (read up to the last completed frame). Missing, truncated or foreign
// files and other format versions throw InputError with the file name and what is wrong.
#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "sim/model/event_sink.hpp"
#include "sim/io/run_writer.hpp"
#include "sim/scene/scene.hpp"

namespace chainscope::sim {

struct ReplayOptions {
  // Frames delivered: every stride-th of those with time in [t_begin, t_end]. Contact
  // events and drag samples are all delivered whatever the window and stride: those up to a
  // delivered frame before it, the rest after the last one.
  std::size_t stride = 1;
  double t_begin = -std::numeric_limits<double>::infinity();
  double t_end = std::numeric_limits<double>::infinity();
};

class RunReader {
 public:
  explicit RunReader(const std::filesystem::path& path);
  ~RunReader();
  RunReader(const RunReader&) = delete;
  RunReader& operator=(const RunReader&) = delete;

  const RunInfo& info() const;
  // The scene stored in the file (root attribute scene_toml), parsed; a default Scene when
  // the file stores none.
  const Scene& scene() const;
  const std::filesystem::path& path() const;
  // True if the writer finished normally (not a killed or failed run).
  bool complete() const;
  // Why a run that did not finish stopped (root attribute stop_reason: a failure's
  // message, or the signal that stopped it); empty when the writer ended without saying
  // (killed) or the run finished.
  const std::string& stop_reason() const;
  // What the writer was told to store (root attributes output_frames/contacts/events).
  RunWriterOptions stored_output() const;

  std::size_t frame_count() const;  // completed frames
  std::vector<double> frame_times() const;
  // frame_count() + 1 entries: frame f's contacts are rows offsets[f] .. offsets[f+1]-1
  // of /contacts, so offsets[f+1] - offsets[f] is its contact count (without reading it).
  std::vector<std::int64_t> contact_offsets() const;
  Frame read_frame(std::size_t f) const;
  std::vector<DragSample> read_drag() const;
  std::vector<ContactEvent> read_events() const;

  // The open HDF5 file (an hid_t), for the writer that copies a run it resumes.
  std::int64_t hdf5_file() const;

  // Feeds the run to a sink in the order the simulator would (see event_sink.hpp).
  void replay(EventSink& sink, const ReplayOptions& options = {}) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace chainscope::sim
