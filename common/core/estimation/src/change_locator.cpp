#include "radreg/core/change_locator.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "radreg/core/types.hpp"

namespace radreg::core {
namespace {

// The estimated rows of a set of sites.
std::vector<int> rows_of(const std::vector<int>& slots, const std::vector<int>& fixed) {
  std::vector<int> rows;
  for (int s : slots) {
    for (int k = 0; k < kBiasPerSite; ++k) {
      const int r = kBiasPerSite * s + k;
      if (!std::binary_search(fixed.begin(), fixed.end(), r)) rows.push_back(r);
    }
  }
  return rows;
}

// The evidence since one onset against the estimate then: u and W of the header.
struct OnsetTest {
  Eigen::VectorXd u;
  Eigen::MatrixXd w;
};

struct Fit {
  double glr = 0.0;
  Eigen::VectorXd step;        // on the rows
  Eigen::MatrixXd covariance;  // on the rows
};

Fit fit(const OnsetTest& t, const std::vector<int>& rows, bool with_covariance) {
  const auto m = static_cast<Eigen::Index>(rows.size());
  Eigen::MatrixXd w(m, m);
  Eigen::VectorXd u(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    u[i] = t.u[rows[static_cast<std::size_t>(i)]];
    for (Eigen::Index j = 0; j < m; ++j)
      w(i, j) = t.w(rows[static_cast<std::size_t>(i)], rows[static_cast<std::size_t>(j)]);
  }
  Fit out;
  if (m == 0) return out;
  const Eigen::LLT<Eigen::MatrixXd> llt(w);
  if (llt.info() != Eigen::Success) return out;
  out.step = llt.solve(u);
  out.glr = u.dot(out.step);
  if (with_covariance) out.covariance = llt.solve(Eigen::MatrixXd::Identity(m, m));
  return out;
}

std::optional<OnsetTest> onset_test(const Eigen::MatrixXd& fisher, const Eigen::VectorXd& vector,
                                    const Estimate& before, double since_onset_s,
                                    const ChangeTest& test) {
  const Eigen::Index n = vector.size();
  Eigen::MatrixXd p = before.covariance;
  // Under no change the bias still walks: half the window's walk, the mean over its epochs.
  if (test.walk_variance_per_s.size() == n)
    p.diagonal() += 0.5 * since_onset_s * test.walk_variance_per_s;
  for (int r : test.fixed) {
    p.row(r).setZero();
    p.col(r).setZero();
    p(r, r) = 1.0;
  }
  const Eigen::LLT<Eigen::MatrixXd> p_llt(p);
  if (p_llt.info() != Eigen::Success) return std::nullopt;
  Eigen::MatrixXd a = p_llt.solve(Eigen::MatrixXd::Identity(n, n));
  a += fisher;
  const Eigen::LLT<Eigen::MatrixXd> a_llt(a);
  if (a_llt.info() != Eigen::Success) return std::nullopt;
  OnsetTest t;
  const Eigen::VectorXd s = vector - fisher * before.bias;
  t.u = s - fisher * a_llt.solve(s);
  t.w = fisher - fisher * a_llt.solve(fisher);
  t.w = 0.5 * (t.w + t.w.transpose()).eval();
  return t;
}

double threshold_of(const ChangeTest& test, std::size_t dof) {
  return test.threshold[std::min(dof, test.threshold.size() - 1)];
}

// One site of `blamed` swapped for a candidate at a time, while that raises the set's GLR
// (`score` of a set; it is called for every swap tried, `glr` is the set's before the swap).
template <class Score>
void swap_while_better(std::vector<int>& blamed, double& glr, const std::vector<int>& candidates,
                       const Score& score) {
  for (std::size_t round = 0; round < candidates.size(); ++round) {
    bool swapped_any = false;
    for (std::size_t i = 0; i < blamed.size(); ++i) {
      for (int s : candidates) {
        if (std::find(blamed.begin(), blamed.end(), s) != blamed.end()) continue;
        std::vector<int> swapped = blamed;
        swapped[i] = s;
        const double g = score(swapped);
        if (g > glr) {
          blamed = std::move(swapped);
          glr = g;
          swapped_any = true;
        }
      }
    }
    if (!swapped_any) return;
  }
}

// The sites informed enough to test that have a parameter to test.
std::vector<int> candidates_of(int sites, const ChangeTest& test) {
  std::vector<int> candidates;
  for (int s = 0; s < sites; ++s) {
    if (static_cast<std::size_t>(s) < test.testable.size() &&
        test.testable[static_cast<std::size_t>(s)] && !rows_of({s}, test.fixed).empty())
      candidates.push_back(s);
  }
  return candidates;
}

// The change of `slots` from window index `onset` as reported: the GLR, the step and its sd.
LocatedChange located_of(const OnsetTest& t, std::size_t onset, std::vector<int> slots,
                         const ChangeTest& test, Eigen::Index n) {
  LocatedChange out;
  out.onset = onset;
  std::sort(slots.begin(), slots.end());
  out.slots = std::move(slots);
  const std::vector<int> rows = rows_of(out.slots, test.fixed);
  const Fit f = fit(t, rows, true);
  out.statistic = f.glr;
  out.step = Eigen::VectorXd::Zero(n);
  out.step_sd = Eigen::VectorXd::Zero(n);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    out.step[rows[i]] = f.step[k];
    out.step_sd[rows[i]] = std::sqrt(std::max(0.0, f.covariance(k, k)));
  }
  return out;
}

}  // namespace

std::optional<LocatedChange> locate_change(std::span<const ChangeWindowEpoch> window,
                                           const ChangeTest& test) {
  if (window.empty() || window.back().evidence->empty()) return std::nullopt;
  const Eigen::Index n = window.back().evidence->vector.size();
  const int sites = static_cast<int>(n / kBiasPerSite);
  std::vector<std::vector<int>> site_rows(static_cast<std::size_t>(sites));
  for (int s = 0; s < sites; ++s) site_rows[static_cast<std::size_t>(s)] = rows_of({s}, test.fixed);
  const std::vector<int> candidates = candidates_of(sites, test);
  if (candidates.empty()) return std::nullopt;

  // Every onset's test, the evidence summed from the newest epoch back.
  std::vector<std::optional<OnsetTest>> tests(window.size());
  {
    Eigen::MatrixXd fisher = Eigen::MatrixXd::Zero(n, n);
    Eigen::VectorXd vector = Eigen::VectorXd::Zero(n);
    double since_onset_s = 0.0;
    for (std::size_t j = window.size(); j-- > 0;) {
      const ChangeWindowEpoch& e = window[j];
      if (e.evidence->vector.size() != n || e.before->bias.size() != n) break;  // fewer sites
      fisher += e.evidence->fisher;
      vector += e.evidence->vector;
      since_onset_s += e.dt_s;
      tests[j] = onset_test(fisher, vector, *e.before, since_onset_s, test);
    }
  }
  // A step's GLR in these rows (of these sites) at its most likely onset.
  const auto best_onset_of_rows = [&](const std::vector<int>& rows) {
    std::pair<double, std::size_t> best{0.0, 0};
    for (std::size_t j = 0; j < tests.size(); ++j) {
      if (!tests[j]) continue;
      const double g = fit(*tests[j], rows, false).glr;
      if (g > best.first) best = {g, j};
    }
    return best;
  };
  const auto best_onset = [&](const std::vector<int>& slots) {
    return best_onset_of_rows(rows_of(slots, test.fixed));
  };

  // Detected: some site's step from some onset beyond its threshold. The site of largest GLR
  // relative to its threshold is blamed first.
  int first = -1;
  double best_margin = 1.0;
  for (int s : candidates) {
    // A step in all its parameters, or in one alone (a range step after maintenance, a clock
    // reset), which the threshold of one degree of freedom finds sooner.
    const auto& rows = site_rows[static_cast<std::size_t>(s)];
    double margin = best_onset({s}).first / threshold_of(test, rows.size());
    if (rows.size() > 1) {
      for (int r : rows)
        margin = std::max(margin, best_onset_of_rows({r}).first / threshold_of(test, 1));
    }
    if (margin > best_margin) {
      best_margin = margin;
      first = s;
    }
  }
  if (first < 0) return std::nullopt;
  std::vector<int> blamed{first};
  // Not a structured binding: the lambda below captures them (clang 14 cannot capture one).
  double glr = 0.0;
  std::size_t onset = 0;
  std::tie(glr, onset) = best_onset(blamed);
  // A site blamed is swapped for another while that explains the window better: the greedy
  // order alone can take, for two sites that stepped, one of them with the site both are
  // compared with (which explains part of either).
  const auto improve_by_swaps = [&] {
    swap_while_better(blamed, glr, candidates, [&](const std::vector<int>& swapped) {
      const auto [g, j] = best_onset(swapped);
      if (g > glr) onset = j;
      return g;
    });
  };
  // More sites while one explains significantly more than those already blamed (at the onset
  // of the sites blamed so far).
  for (;;) {
    int next = -1;
    double next_margin = 1.0;
    for (int s : candidates) {
      if (std::find(blamed.begin(), blamed.end(), s) != blamed.end()) continue;
      std::vector<int> with = blamed;
      with.push_back(s);
      const double g = fit(*tests[onset], rows_of(with, test.fixed), false).glr;
      const std::size_t dof = site_rows[static_cast<std::size_t>(s)].size();
      const double margin =
          (g - glr) / (test.add_threshold.empty()
                           ? threshold_of(test, dof)
                           : test.add_threshold[std::min(dof, test.add_threshold.size() - 1)]);
      if (margin > next_margin) {
        next_margin = margin;
        next = s;
      }
    }
    if (next < 0) break;
    blamed.push_back(next);
    std::tie(glr, onset) = best_onset(blamed);
    improve_by_swaps();
  }

  // Isolated only if no other set of as many sites, one swapped, explains the window nearly as
  // well: else wait for more epochs, which part the hypotheses (their GLRs grow apart with the
  // data), until the onset would leave the window; then every such site is blamed.
  std::vector<int> rivals;
  for (std::size_t i = 0; i < blamed.size(); ++i) {
    for (int s : candidates) {
      if (std::find(blamed.begin(), blamed.end(), s) != blamed.end()) continue;
      std::vector<int> swapped = blamed;
      swapped[i] = s;
      if (best_onset(swapped).first > glr - test.isolation_margin &&
          std::find(rivals.begin(), rivals.end(), s) == rivals.end())
        rivals.push_back(s);
    }
  }
  // Declared once the evidence is clear beyond the threshold: the onset is then better known
  // (a step re-estimated from a wrong onset holds plots at the other bias), and the sites too.
  const bool leaving = onset == 0 && window.size() >= test.window_epochs;
  if (best_margin < test.confirm && !leaving) return std::nullopt;
  if (!rivals.empty()) {
    if (!leaving) return std::nullopt;
    blamed.insert(blamed.end(), rivals.begin(), rivals.end());
  }

  LocatedChange out = located_of(*tests[onset], onset, blamed, test, n);
  const std::vector<int> rows = rows_of(out.slots, test.fixed);
  // The onset is itself uncertain: a step of a few sd found over many epochs has a likelihood
  // flat over several onsets, and re-estimating from one of them alone leaves plots at the
  // wrong bias in the estimate with an sd that does not say so.
  std::vector<double> glr_at(tests.size(), -1.0);
  double most = out.statistic;
  for (std::size_t j = 0; j < tests.size(); ++j) {
    if (!tests[j]) continue;
    glr_at[j] = j == onset ? out.statistic : fit(*tests[j], rows, false).glr;
    most = std::max(most, glr_at[j]);
  }
  const double cutoff = 2.0 * std::log(1000.0);
  double total = 0.0;
  for (std::size_t j = 0; j < tests.size(); ++j) {
    if (glr_at[j] < 0.0 || glr_at[j] < most - cutoff) continue;
    const double w = std::exp(0.5 * (glr_at[j] - most));
    out.plausible_onsets.push_back({j, w});
    total += w;
  }
  for (LocatedChange::Onset& o : out.plausible_onsets) o.weight /= total;
  return out;
}

std::optional<LocatedChange> review_blame(std::span<const ChangeWindowEpoch> window,
                                          const Estimate& before, const std::vector<int>& blamed,
                                          const ChangeTest& test) {
  if (window.empty() || blamed.empty()) return std::nullopt;
  const Eigen::Index n = window.front().evidence->vector.size();
  if (before.bias.size() != n) return std::nullopt;
  Eigen::MatrixXd fisher = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd vector = Eigen::VectorXd::Zero(n);
  double since_onset_s = 0.0;
  for (const ChangeWindowEpoch& e : window) {
    if (e.evidence->vector.size() != n) return std::nullopt;  // a site registered since
    fisher += e.evidence->fisher;
    vector += e.evidence->vector;
    since_onset_s += e.dt_s;
  }
  const std::optional<OnsetTest> t = onset_test(fisher, vector, before, since_onset_s, test);
  if (!t) return std::nullopt;
  const std::vector<int> candidates = candidates_of(static_cast<int>(n / kBiasPerSite), test);
  const auto glr_of = [&](const std::vector<int>& slots) {
    return fit(*t, rows_of(slots, test.fixed), false).glr;
  };
  const double blamed_glr = glr_of(blamed);
  std::vector<int> best = blamed;
  double best_glr = blamed_glr;
  swap_while_better(best, best_glr, candidates, glr_of);
  if (best_glr < blamed_glr + test.isolation_margin) return std::nullopt;
  LocatedChange out = located_of(*t, 0, best, test, n);
  out.plausible_onsets = {{0, 1.0}};
  return out;
}

}  // namespace radreg::core
