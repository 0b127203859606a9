// Disk space set aside before a file is written (docs/run_file.md, "Crash safety"): the
// run writer reserves the space of each frame before it writes it, so a full disk (or a
// file size limit) stops the run between two frames with the file whole, instead of in
// the middle of an HDF5 flush that leaves it damaged. Linux fallocate: the blocks from the
// end of HDF5's allocated space on are allocated, and the file's size grows to cover them
// (HDF5 allows a file longer than its allocated space and cuts it back when it closes the
// file), so writes into them cannot fail for lack of space.
#pragma once
#include <cstdint>

namespace chainscope::sim {

// Allocates bytes [offset, offset + bytes) of the open file `fd`. Returns 0, or the errno
// of the failure: ENOSPC (disk full), EDQUOT (quota), EFBIG (file size limit). On a
// filesystem without fallocate nothing is reserved and 0 is returned.
int reserve_disk_space(int fd, std::uint64_t offset, std::uint64_t bytes);

}  // namespace chainscope::sim
