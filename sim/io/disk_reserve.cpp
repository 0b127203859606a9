#include "sim/io/disk_reserve.hpp"

#include <fcntl.h>

#include <cerrno>

namespace chainscope::sim {

int reserve_disk_space(int fd, std::uint64_t offset, std::uint64_t bytes) {
  if (::fallocate(fd, 0, static_cast<off_t>(offset), static_cast<off_t>(bytes)) == 0) return 0;
  const int err = errno;
  return err == EOPNOTSUPP || err == ENOSYS || err == EINVAL ? 0 : err;
}

}  // namespace chainscope::sim
