#include "worker_pool.hpp"

namespace radreg::core {

WorkerPool::WorkerPool(std::vector<std::unique_ptr<Shard>>& shards)
    : queues_(shards.size()), queued_plots_(shards.size()) {
  for (std::size_t i = 0; i < shards.size(); ++i) {
    threads_.emplace_back([this, i, shard = shards[i].get()] { run(i, *shard); });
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

void WorkerPool::push(std::size_t shard, Task&& task) {
  queued_plots_[shard].fetch_add(task.plots.size(), std::memory_order_relaxed);
  queues_[shard].enqueue(std::move(task));
}

std::size_t WorkerPool::depth(std::size_t shard) const {
  return queued_plots_[shard].load(std::memory_order_relaxed);
}

void WorkerPool::run(std::size_t index, Shard& shard) {
  auto& queue = queues_[index];
  Task task;
  for (;;) {
    queue.wait_dequeue(task);
    switch (task.kind) {
      case Task::Kind::plots:
        for (const auto& [target, plot] : task.plots) shard.add_plot(target, plot);
        queued_plots_[index].fetch_sub(task.plots.size(), std::memory_order_relaxed);
        break;
      case Task::Kind::close:
        shard.close_epoch(*task.command, *task.result);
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
