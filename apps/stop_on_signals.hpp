// While an object of this class lives, SIGINT and SIGTERM ask the run to stop at the next
// step boundary (sim::StopRequest) instead of killing the process: the run file is then
// closed so that any HDF5 reader opens it, and chainscope exits with 128 + the signal.
// A second signal of either kind ends the process at once (the default action, as a kill
// would; the `.part` stays readable up to its last frame, docs/run_file.md).
#pragma once
#include <csignal>

#include "sim/stop_request.hpp"

namespace chainscope::apps {

class StopOnSignals {
 public:
  explicit StopOnSignals(sim::StopRequest& request);
  ~StopOnSignals();
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

}  // namespace chainscope::apps
