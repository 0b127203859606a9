#include "apps/work_queue.hpp"

#include <algorithm>
#include <cstdlib>

#include "sim/model/errors.hpp"

namespace chainscope::apps {

namespace {

class LocalWorkQueue final : public WorkQueue {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  std::vector<std::string> run(const std::vector<std::size_t>& order,
                               const std::function<std::string(std::size_t)>& task) override {
    std::vector<std::string> out(order.empty() ? 0 : *std::max_element(order.begin(), order.end()) + 1);
    for (const std::size_t i : order) out[i] = task(i);
    return out;
  }
  void barrier() override {}
};

WorkQueueFactory& factory() {
  static WorkQueueFactory f;
  return f;
}

}  // namespace

std::unique_ptr<WorkQueue> make_local_work_queue() { return std::make_unique<LocalWorkQueue>(); }

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v) != nullptr) return true;
  return false;
}

void set_work_queue_factory(WorkQueueFactory f) { factory() = std::move(f); }

std::unique_ptr<WorkQueue> make_work_queue() {
  if (factory()) return factory()();
  // Every rank would do all the work, writing the same files at once.
  if (launched_by_mpi())
    throw sim::InputError("this chainscope was built without MPI (CMake found no MPI; install libopenmpi-dev and "
                          "build again), so it cannot share work under mpirun or srun; run it without them");
  return make_local_work_queue();
}

}  // namespace chainscope::apps
