// One writer per run file (docs/run_file.md, "Crash safety"): the writer of `OUT.part`
// holds a Linux open-file-description lock on its first byte from before it creates the
// file until the run file has its final name, and a process lock on its second byte that
// names the writer to others (an open-file-description lock carries no process id). The
// kernel drops both when the process ends, however it ends, so a killed run never leaves a
// stale lock; locks are advisory and do not disturb HDF5 or readers of the file.
#pragma once
#include <filesystem>
#include <optional>

namespace chainscope::sim {

class PartLock {
 public:
  PartLock() = default;
  // Opens `path`, creating it if needed, and locks it. Throws InputError naming the file if
  // another writer holds it (and its process id when known), or if it already holds data:
  // a run that did not finish left it there, and it is not overwritten. On a filesystem
  // without locks the file is opened unlocked.
  explicit PartLock(const std::filesystem::path& path);
  // Locks the existing `path`, data and all, to continue it (a resumed run); throws
  // InputError naming the file if it does not exist or another writer holds it.
  struct Existing {};
  PartLock(const std::filesystem::path& path, Existing);
  ~PartLock();
  PartLock(PartLock&& other) noexcept;
  PartLock& operator=(PartLock&& other) noexcept;
  PartLock(const PartLock&) = delete;
  PartLock& operator=(const PartLock&) = delete;

  // Takes the process lock that names this process to a second writer. A process lock
  // goes with the close of any descriptor of the file in the process, and HDF5 opens and
  // closes the file while it creates it: call this once HDF5 holds the file open.
  void name_process();
  // The open file (-1 when released), e.g. to reserve disk space for it.
  int fd() const { return fd_; }
  // Closes the file, which releases the locks.
  void release();

 private:
  // Opens (`create`: creating) and locks `path`.
  void lock(const std::filesystem::path& path, bool create);
  int fd_ = -1;
};

// Whether a live writer holds the lock of `path`: its process id, 0 when the process is
// not known (a writer that has begun finishing the file), nullopt when none holds it.
std::optional<long> part_writer(const std::filesystem::path& path);

}  // namespace chainscope::sim
