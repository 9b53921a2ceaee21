#pragma once
// One thread per partition; the registrar thread is the only producer of each queue, so a
// partition's tasks run in the order they were pushed.

#include <concurrentqueue/blockingconcurrentqueue.h>

#include <atomic>
#include <cstddef>
#include <latch>
#include <memory>
#include <thread>
#include <utility>
#include <vector>

#include "target_partition.hpp"

namespace radreg::core {

class WorkerPool {
 public:
  struct Task {
    enum class Kind { plots, close, barrier, stop } kind = Kind::plots;
    std::vector<std::pair<TargetId, PendingPlot>> plots;
    const EpochCommand* command = nullptr;
    PartitionEpochResult* result = nullptr;
    std::latch* done = nullptr;
  };

  explicit WorkerPool(std::vector<std::unique_ptr<TargetPartition>>& partitions);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  void push(std::size_t partition, Task&& task);
  // Plots handed to the worker and not yet taken into its partition.
  std::size_t depth(std::size_t partition) const;
  std::size_t size() const { return queues_.size(); }

 private:
  void run(std::size_t index, TargetPartition& partition);

  std::vector<moodycamel::BlockingConcurrentQueue<Task>> queues_;
  std::vector<std::atomic<std::size_t>> queued_plots_;
  std::vector<std::jthread> threads_;
};

}  // namespace radreg::core
