// HDF5 run writer (docs/run_file.md): an EventSink that stores the stream. The file is
// written to `<path>.part` and renamed to `<path>` by finish(); a run that is killed or
// fails leaves `<path>.part`, readable up to its last completed frame (HDF5 SWMR write
// mode, flushed after every frame), and never touches an existing `<path>`. A finished run
// also gets its XDMF file `<path without extension>.xmf`, which ParaView opens.
#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "sim/model/event_sink.hpp"

namespace chainscope::sim {

// The network of each contact of a frame, for /contacts/network: fills `network` with one
// value per contact, 1 bearing or 2 dissipative. The rule lives with the analyses
// (graph/network.hpp); the writer only stores what it is given.
using ContactNetworks = std::function<void(std::span<const ContactRecord> contacts, std::vector<std::uint8_t>& network)>;

class RunReader;

// Rows of each extendible dataset ("series") of a run file, in the writer's order; names
// such as "frames/time".
struct RunFileRows {
  std::vector<std::string> names;
  std::vector<std::uint64_t> counts;
};

struct RunWriterOptions {
  bool frames = true;    // store /frames positions, velocities, angles
  bool contacts = true;  // store /contacts
  bool events = true;    // store /events
  ContactNetworks networks;  // empty: /contacts/network holds 0 (not classified)
};

class RunWriter final : public EventSink {
 public:
  // Creates and locks `<path>.part` (sim/io/part_lock.hpp). Throws InputError if the name is
  // empty, its folder does not exist, `<path>` or `<path>.part` is not a regular file,
  // another writer holds `<path>.part`, a run that did not finish left it, or it cannot be
  // created. A writer destroyed before on_start() removes the `.part` it created.
  RunWriter(std::filesystem::path path, RunWriterOptions options = {});
  // Continues the run that `source` reads, whose file is `<path>.part` (docs/run_file.md,
  // section 6): locks it (InputError if another writer holds it); on_start() then writes
  // `<path>.part.resume` with `rows` of each series copied from the source, as they were at
  // a checkpoint, and renames it over `<path>.part`; frames and events follow as in a new
  // run. `source` must stay open until on_start() returns.
  RunWriter(std::filesystem::path path, RunWriterOptions options, const RunReader& source, RunFileRows rows);
  ~RunWriter() override;
  RunWriter(const RunWriter&) = delete;
  RunWriter& operator=(const RunWriter&) = delete;

  void on_start(const RunInfo& info) override;
  void on(const FrameReady& e) override;
  void on(const ContactMade& e) override;
  void on(const ContactBroken& e) override;
  void on(const DragSampled& e) override;
  // Flushes, closes and renames `<path>.part` to `<path>`, then writes the XDMF file
  // beside it (sim/io/xdmf_writer.hpp) if frames were stored. The run file is the result: an
  // XDMF file that cannot be written (e.g. a full disk) is left out and reported by
  // warning(), not thrown.
  void on_finish() override;
  // Why the finished run has no XDMF file beside it; empty when it has one or needs none.
  const std::string& warning() const;
  // For a run that stops before on_finish (a failure, a signal): writes what arrived after
  // the last frame, closes `<path>.part` so that any HDF5 reader opens it, and records
  // `reason` in its root attribute stop_reason (docs/run_file.md). After a failed write or
  // on a full disk it only closes the file. Never throws; the destructor does the same
  // without a reason.
  void close_unfinished(const std::string& reason) noexcept;

  // Writes what waits for the next frame (events, drag samples) and flushes the file, so
  // that rows() covers every step delivered (for a checkpoint). Throws RuntimeFailure after
  // a failed write.
  void flush_pending();
  // The rows of every series so far.
  RunFileRows rows() const;

  const std::filesystem::path& final_path() const;
  std::filesystem::path part_path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace chainscope::sim
