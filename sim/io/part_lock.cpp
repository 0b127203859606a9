#include "sim/io/part_lock.hpp"

#include <fcntl.h>
#include <fmt/core.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "sim/model/errors.hpp"

namespace chainscope::sim {

namespace {

constexpr off_t kWriterByte = 0;  // open-file-description lock: there is a writer
constexpr off_t kProcessByte = 1;  // process lock: which process it is

struct flock byte_lock(short type, off_t at) {
  struct flock l {};
  l.l_type = type;
  l.l_whence = SEEK_SET;
  l.l_start = at;
  l.l_len = 1;
  return l;
}

// The process holding the process lock, 0 if none does (or it is this process).
long process_holding(int fd) {
  struct flock l = byte_lock(F_WRLCK, kProcessByte);
  if (::fcntl(fd, F_GETLK, &l) == 0 && l.l_type != F_UNLCK) return static_cast<long>(l.l_pid);
  return 0;
}

bool same_file(int fd, const std::filesystem::path& path) {
  struct stat opened {}, named {};
  return ::fstat(fd, &opened) == 0 && ::stat(path.c_str(), &named) == 0 && opened.st_dev == named.st_dev &&
         opened.st_ino == named.st_ino;
}

// Errors of F_OFD_SETLK that mean "no locks here", not "locked".
bool locks_unsupported(int err) { return err == ENOLCK || err == EINVAL || err == ENOSYS || err == EOPNOTSUPP; }

}  // namespace

PartLock::PartLock(const std::filesystem::path& path) {
  lock(path, true);
  struct stat st {};
  if (::fstat(fd_, &st) == 0 && st.st_size > 0) {
    release();
    throw InputError(fmt::format(
        "'{}' already exists: it was left by a run that did not finish (killed, stopped or failed; `chainscope "
        "info {}` tells which and how far it got) and holds that run's frames, so it is not overwritten; continue "
        "it with `chainscope simulate --resume {}`, delete or rename it, or choose another output with -o",
        path.string(), path.string(), path.string()));
  }
}

PartLock::PartLock(const std::filesystem::path& path, Existing) { lock(path, false); }

void PartLock::lock(const std::filesystem::path& path, bool create) {
  // A writer that finishes removes its `.part` while holding the lock: if the name no
  // longer leads to the file that was locked, lock the one it leads to now.
  for (int attempt = 0;; ++attempt) {
    fd_ = ::open(path.c_str(), O_RDWR | O_CLOEXEC | (create ? O_CREAT : 0), 0666);
    if (fd_ < 0)
      throw InputError(create ? fmt::format("cannot create run file '{}' ({}); check that the folder is writable",
                                            path.string(), std::strerror(errno))
                              : fmt::format("cannot open '{}' to continue it ({})", path.string(), std::strerror(errno)));
    struct flock l = byte_lock(F_WRLCK, kWriterByte);
    if (::fcntl(fd_, F_OFD_SETLK, &l) < 0) {
      const int err = errno;
      if (locks_unsupported(err)) break;
      const long pid = process_holding(fd_);
      release();
      throw InputError(fmt::format(
          "cannot write run file '{}': another chainscope{} is writing it; one writer per run file: wait for it to "
          "end, stop it, or choose another output with -o",
          path.string(), pid > 0 ? fmt::format(" (process {})", pid) : std::string()));
    }
    if (same_file(fd_, path)) break;
    release();
    if (attempt == 8)
      throw InputError(fmt::format("cannot write run file '{}': other processes keep replacing it", path.string()));
  }
}

PartLock::~PartLock() { release(); }

void PartLock::name_process() {
  if (fd_ < 0) return;
  struct flock p = byte_lock(F_WRLCK, kProcessByte);
  (void)::fcntl(fd_, F_SETLK, &p);  // best effort: it only names this process to others
}

PartLock::PartLock(PartLock&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

PartLock& PartLock::operator=(PartLock&& other) noexcept {
  if (this != &other) {
    release();
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

void PartLock::release() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

std::optional<long> part_writer(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  struct flock l = byte_lock(F_WRLCK, kWriterByte);
  std::optional<long> writer;
  if (::fcntl(fd, F_OFD_GETLK, &l) == 0 && l.l_type != F_UNLCK) writer = process_holding(fd);
  ::close(fd);
  return writer;
}

}  // namespace chainscope::sim
