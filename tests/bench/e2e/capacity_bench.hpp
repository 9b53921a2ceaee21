#pragma once
// radreg-bench capacity: whether one radreg-registrar keeps up with a simulated network in
// real time (capacity_network.hpp), for each number of sites and targets asked for; or N
// registrars in shards with their fusion node, each process's CPU measured.

#include <string>
#include <vector>

namespace radreg::bench {

struct CapacityOptions {
  std::vector<int> sites{16, 64};
  std::vector<int> targets{1000, 10000};
  double seconds = 60;   // each network runs this long
  double warmup_s = 20;  // CPU and RSS are measured from here to the end
  int workers = 2;       // the registrar's engine.workers
  // 0: one whole registrar; N: N shard registrars and their fusion node (docs/design.md §1,
  // registrars in shards).
  std::vector<int> shards{0};
  bool change_detection = false;  // engine.change_detection on (its shipped window and threshold)
  int domain = 94;
  std::string registrar;
  bool json = false;
};

// Prints one JSON object (a row per network) on stdout; 0 unless the run failed (a network
// that is not kept up with is a result, not a failure).
int run_capacity(const CapacityOptions& o);

}  // namespace radreg::bench
