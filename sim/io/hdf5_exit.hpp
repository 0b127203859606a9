// At exit HDF5 closes whatever is still open. A run file whose writes failed (a full disk,
// a file size limit) cannot be closed, and HDF5 then loops over it, prints "infinite loop
// closing library" with its error stack, and may crash. Every run file is closed (or
// abandoned after a failed write) before exit, so the command line tells HDF5 to leave
// files alone at exit instead. Call it before any other HDF5 call, first thing in main().
#pragma once

namespace chainscope::sim {

void leave_hdf5_files_alone_at_exit();

}  // namespace chainscope::sim
