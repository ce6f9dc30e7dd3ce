#pragma once
// The planners' archive of the best candidates their fast score passed (planner.cpp,
// chain_planner.cpp).

#include <algorithm>
#include <cstddef>
#include <mutex>
#include <utility>
#include <vector>

#include "riskpath/optimize/optimizer.hpp"

namespace riskpath::detail {

/// The best few distinct feasible candidates an optimiser has scored, best first. The optimiser's
/// score is a fast sampled check; the planner confirms its answer with the exact report and falls
/// back along this list should the fast check have passed a curve the exact one rejects.
class Archive {
 public:
  static constexpr std::size_t capacity = 8;

  /// Safe to call from several threads at once; what it keeps does not depend on the order of the
  /// calls (candidates are ranked by objective, then genes).
  void offer(const std::vector<double>& genes, const Score& s) {
    if (!s.feasible()) return;
    const std::lock_guard<std::mutex> lock(mutex_);
    if (entries_.size() == capacity && !ranks_before(genes, s.objective, entries_.back())) return;
    for (const auto& e : entries_)
      if (e.first == genes) return;
    const auto at = std::find_if(entries_.begin(), entries_.end(),
                                 [&](const Entry& e) { return ranks_before(genes, s.objective, e); });
    entries_.insert(at, {genes, s.objective});
    if (entries_.size() > capacity) entries_.pop_back();
  }
  /// Not while offers are being made.
  const std::vector<std::pair<std::vector<double>, double>>& entries() const { return entries_; }

 private:
  using Entry = std::pair<std::vector<double>, double>;
  static bool ranks_before(const std::vector<double>& genes, double objective, const Entry& e) {
    return objective < e.second || (objective == e.second && genes < e.first);
  }
  std::mutex mutex_;
  std::vector<Entry> entries_;
};

}  // namespace riskpath::detail
