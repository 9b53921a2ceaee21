#include "worker_pool.hpp"

namespace radreg::core {

WorkerPool::WorkerPool(std::vector<std::unique_ptr<TargetPartition>>& partitions)
    : queues_(partitions.size()), queued_plots_(partitions.size()) {
  for (std::size_t i = 0; i < partitions.size(); ++i) {
    threads_.emplace_back([this, i, partition = partitions[i].get()] { run(i, *partition); });
  }
}

WorkerPool::~WorkerPool() {
  for (auto& q : queues_) {
    Task stop;
    stop.kind = Task::Kind::stop;
    q.enqueue(std::move(stop));
  }
  for (auto& t : threads_) t.join();
}

void WorkerPool::push(std::size_t partition, Task&& task) {
  queued_plots_[partition].fetch_add(task.plots.size(), std::memory_order_relaxed);
  queues_[partition].enqueue(std::move(task));
}

std::size_t WorkerPool::depth(std::size_t partition) const {
  return queued_plots_[partition].load(std::memory_order_relaxed);
}

void WorkerPool::run(std::size_t index, TargetPartition& partition) {
  auto& queue = queues_[index];
  Task task;
  for (;;) {
    queue.wait_dequeue(task);
    switch (task.kind) {
      case Task::Kind::plots:
        for (const auto& [target, plot] : task.plots) partition.add_plot(target, plot);
        queued_plots_[index].fetch_sub(task.plots.size(), std::memory_order_relaxed);
        break;
      case Task::Kind::close:
        partition.close_epoch(*task.command, *task.result);
        task.done->count_down();
        break;
      case Task::Kind::barrier:
        task.done->count_down();
        break;
      case Task::Kind::stop:
        return;
    }
  }
}

}  // namespace radreg::core
