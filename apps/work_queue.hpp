// Whole tasks handed out to the processes of a job as they free up (docs/sweep.md,
// "Scheduling"): the sweep's runs, bench's runs. In one process the tasks run one after
// the other; under mpirun (or srun) every rank takes tasks, rank 0 handing them out in the
// order given (longest first) and also working on them. What a task returns reaches rank 0.
#pragma once
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace chainscope::apps {

class WorkQueue {
 public:
  virtual ~WorkQueue() = default;
  virtual int rank() const = 0;  // 0 .. size() - 1
  virtual int size() const = 0;  // processes of the job
  bool is_root() const { return rank() == 0; }
  // Runs the tasks numbered in `order`, each once, in that order, on whichever process asks
  // first; returns on every process when all are done. Rank 0 gets what each task returned,
  // indexed by task number (the vector holds max(order) + 1 entries); the other ranks get an
  // empty vector. `task` must not throw.
  virtual std::vector<std::string> run(const std::vector<std::size_t>& order,
                                       const std::function<std::string(std::size_t)>& task) = 0;
  // Waits until every process gets here.
  virtual void barrier() = 0;
};

// The queue of one process.
std::unique_ptr<WorkQueue> make_local_work_queue();

// True when a launcher (mpirun, or srun with PMI/PMIx) started this process as one rank of
// a job: one of OMPI_COMM_WORLD_SIZE, PMIX_RANK, PMI_RANK, PMI_SIZE is set.
bool launched_by_mpi();

// The queue `make_work_queue` returns. The program sets it once at start (the MPI queue when
// it was built with MPI and launched by mpirun); without it, the local queue.
using WorkQueueFactory = std::function<std::unique_ptr<WorkQueue>()>;
void set_work_queue_factory(WorkQueueFactory factory);
std::unique_ptr<WorkQueue> make_work_queue();

}  // namespace chainscope::apps
