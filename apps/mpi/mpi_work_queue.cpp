#include "apps/mpi/mpi_work_queue.hpp"

#include <fmt/core.h>
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "sim/model/errors.hpp"

namespace chainscope::apps {

namespace {

// A rank that is free sends kReady: the task it finished (-1: none yet) and what it
// returned. Rank 0 answers kAssign: the next task, or -1 when there is none.
constexpr int kReady = 1, kAssign = 2;

// How long rank 0's main thread sleeps when no rank is asking: it stays off the CPU that
// its own worker thread uses, and a rank waits at most this long for its next run.
constexpr auto kPoll = std::chrono::milliseconds(20);

class MpiWorkQueue final : public WorkQueue {
 public:
  MpiWorkQueue() {
    int provided = 0;
    if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
      throw sim::RuntimeFailure("MPI_Init_thread failed");
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiWorkQueue() override { MPI_Finalize(); }

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void barrier() override { MPI_Barrier(MPI_COMM_WORLD); }

  std::vector<std::string> run(const std::vector<std::size_t>& order,
                               const std::function<std::string(std::size_t)>& task) override {
    if (rank_ != 0) {
      serve(task);
      MPI_Barrier(MPI_COMM_WORLD);  // all done before any rank goes on (to the next pass, say)
      return {};
    }
    std::vector<std::string> results(order.empty() ? 0 : *std::max_element(order.begin(), order.end()) + 1);
    std::mutex m;
    std::size_t next = 0;
    const auto take = [&]() -> std::optional<std::size_t> {
      std::lock_guard<std::mutex> lock(m);
      if (next == order.size()) return std::nullopt;
      return order[next++];
    };
    std::thread local([&] {
      while (const auto i = take()) {
        std::string r = guarded(task, *i);
        std::lock_guard<std::mutex> lock(m);
        results[*i] = std::move(r);
      }
    });
    for (int stopped = 0; stopped < size_ - 1;) {
      int flag = 0;
      MPI_Status st;
      MPI_Iprobe(MPI_ANY_SOURCE, kReady, MPI_COMM_WORLD, &flag, &st);
      if (!flag) {
        std::this_thread::sleep_for(kPoll);
        continue;
      }
      int count = 0;
      MPI_Get_count(&st, MPI_CHAR, &count);
      std::string message(static_cast<std::size_t>(count), '\0');
      MPI_Recv(message.data(), count, MPI_CHAR, st.MPI_SOURCE, kReady, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      std::int64_t done = -1;
      std::memcpy(&done, message.data(), sizeof done);
      if (done >= 0) {
        std::lock_guard<std::mutex> lock(m);
        results[static_cast<std::size_t>(done)] = message.substr(sizeof done);
      }
      const auto i = take();
      const std::int64_t assign = i ? static_cast<std::int64_t>(*i) : -1;
      if (!i) ++stopped;
      MPI_Send(&assign, 1, MPI_INT64_T, st.MPI_SOURCE, kAssign, MPI_COMM_WORLD);
    }
    local.join();
    MPI_Barrier(MPI_COMM_WORLD);
    return results;
  }

 private:
  // A worker rank: ask, run, ask again with the result, until told to stop.
  void serve(const std::function<std::string(std::size_t)>& task) {
    std::int64_t done = -1;
    std::string result;
    for (;;) {
      std::string message(sizeof done, '\0');
      std::memcpy(message.data(), &done, sizeof done);
      message += result;
      MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, kReady, MPI_COMM_WORLD);
      std::int64_t assign = -1;
      MPI_Recv(&assign, 1, MPI_INT64_T, 0, kAssign, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (assign < 0) return;
      result = guarded(task, static_cast<std::size_t>(assign));
      done = assign;
    }
  }

  // A task that throws stops the whole job: the others would wait for it for ever.
  std::string guarded(const std::function<std::string(std::size_t)>& task, std::size_t i) const {
    try {
      return task(i);
    } catch (const std::exception& e) {
      fmt::print(stderr, "chainscope: rank {}: task {} failed: {}\n", rank_, i, e.what());
    } catch (...) {
      fmt::print(stderr, "chainscope: rank {}: task {} failed\n", rank_, i);
    }
    std::fflush(stderr);
    MPI_Abort(MPI_COMM_WORLD, 2);
    return {};
  }

  int rank_ = 0, size_ = 1;
};

}  // namespace

std::unique_ptr<WorkQueue> make_mpi_work_queue() { return std::make_unique<MpiWorkQueue>(); }

}  // namespace chainscope::apps
