#pragma once
// The bias changes a registrar or a fusion node located (docs/changes.md): logged once each,
// counted per site, and the latest 32 carried on radreg/status (recent_bias_changes, and
// last_bias_change as text) so that a display joining late sees them. Kept in the checkpoint.

#include <cstdint>
#include <deque>
#include <map>
#include <string>

#include "radreg.h"
#include "radreg/core/checkpoint.hpp"
#include "radreg/core/epoch_estimate.hpp"

namespace radreg::registrar {

class ChangeLog {
 public:
  static constexpr std::size_t kKept = 32;

  // The epoch's changes (none: nothing), each logged as a warning. True if it had one.
  bool add(const core::EpochEstimate& e);
  void fill(radreg::RegistrarStatus& status) const;
  const std::string& last_text() const { return last_text_; }

  void save(core::CheckpointWriter& w) const;
  void load(core::CheckpointReader& r);
  void clear();

 private:
  std::deque<radreg::BiasChangeReport> recent_;
  std::map<std::string, std::uint64_t> per_site_;
  std::string last_text_;
};

// "site B at epoch 38 (stamp_ns ...), onset epoch 30 (stamp_ns ...), range_m+azimuth_rad,
// GLR 41.2"
std::string describe(const radreg::BiasChangeReport& c);

}  // namespace radreg::registrar
