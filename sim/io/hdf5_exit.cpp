#include "sim/io/hdf5_exit.hpp"

#include <hdf5.h>

namespace chainscope::sim {

void leave_hdf5_files_alone_at_exit() { (void)H5dont_atexit(); }

}  // namespace chainscope::sim
