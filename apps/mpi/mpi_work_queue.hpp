// The work queue of an MPI job (apps/work_queue.hpp) on Debian's OpenMPI. Rank 0 hands out
// tasks in the given order as ranks ask for them and works on them too, in a thread of its
// own, while its main thread alone calls MPI (MPI_THREAD_FUNNELED). Only this file links
// MPI: the chainscope program, not the libraries, and only when CMake found MPI.
#pragma once
#include <memory>

#include "apps/work_queue.hpp"

namespace chainscope::apps {

// Initialises MPI on the first call (once a process) and finalises it when the queue goes.
std::unique_ptr<WorkQueue> make_mpi_work_queue();

}  // namespace chainscope::apps
