#pragma once
// What the engine is configured with, and the one place its rules live: check() lists every
// broken rule with the fields it involves, so that a config reader can point at the key the user
// wrote (file, line, value) and the engine can refuse a bad config handed to it directly.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "radreg/core/alignment.hpp"
#include "radreg/core/drift.hpp"
#include "radreg/core/estimator.hpp"
#include "radreg/core/gate.hpp"
#include "radreg/core/types.hpp"

namespace radreg::core {

struct RegistrarConfig {
  EstimatorKind estimator = EstimatorKind::relinearized;
  int workers = 0;  // 0: everything on the calling thread
  std::int64_t epoch_ns = 1'000'000'000;
  std::int64_t epoch_offset_ns = 0;  // epoch e covers [offset + e*epoch, offset + (e+1)*epoch)
  std::int64_t pairing_tolerance_ns = 50'000'000;
  std::int64_t allowed_lateness_ns = 0;
  // A site whose latest stamp is this far behind the newest stops holding the watermark
  // (event time; 0 = never: a live service decides silence on the wall clock instead, with
  // mark_site_silent()).
  std::int64_t site_timeout_ns = 30'000'000'000;
  std::int64_t max_time_jump_ns = 3'600'000'000'000;
  // A target with no plot for this long (event time) is evicted: its information stays in the
  // fused sum, its filter and buffers are freed, so memory stays flat on a long run. A plot
  // of it after that starts a new target. 0 = never; else more than one epoch.
  std::int64_t target_timeout_ns = 300'000'000'000;
  SiteBias prior_mean{};                              // beta0, the same for every site
  SiteBias prior_sd{2000.0, 0.02, 0.03, 0.01, 10.0};  // sqrt(diag(P0)) per site
  bool per_target_estimates = true;
  // A radar plot's point is corrected by the second-order mean of eq. 3's residual (SiteModel,
  // PolarConversion::debiased); false: eq. 3 as printed.
  bool debias_conversion = true;
  // The chi-square gate; it applies to the relinearized estimator (the paper's estimator is
  // the method as printed, nothing added).
  GateSettings gate;
  // How plots taken at different times are combined (alignment.hpp).
  AlignmentSettings alignment;
  // Moving biases (drift.hpp); relinearized only.
  DriftSettings drift;
  ChangeDetectionSettings change_detection;
  // 0: a whole registrar. N >= 1: shard shard_index of N, which judges every plot (the
  // watermark needs every site's clock) and keeps the targets registrar_shard_of gives it
  // (fusion.hpp); its epochs are fused elsewhere.
  int shard_count = 0;
  int shard_index = 0;
};

// One broken rule. `fields` names the members involved (as spelled in the struct, with a
// "prior_sd." style prefix for nested ones), the one most likely to be wrong first; `why` says
// what is allowed, in the units of the configuration files (seconds, degrees, metres, radians).
// `subject` names the first field and its value ("pairing tolerance 0.05 s"), for a report
// made at one of the other fields.
struct ConfigProblem {
  std::vector<std::string> fields;
  std::string why;
  std::string subject{};
};

std::vector<ConfigProblem> check(const RegistrarConfig& config);
std::vector<ConfigProblem> check(const SiteDescriptor& site);
// A bias is a systematic error (|range| <= 100 km, |angle| <= 0.5 rad); an sd of one is
// positive; a rate (a random walk's sd per sqrt(s)) is zero or positive. Fields are
// prefix + "range_m" etc.
enum class BiasRole { bias, sd, rate };
std::vector<ConfigProblem> check(const SiteBias& bias, BiasRole role, const std::string& prefix);

// Throw std::invalid_argument listing every problem ("field: why; ...").
void validate(const RegistrarConfig& config);
void validate(const SiteDescriptor& site);

}  // namespace radreg::core
