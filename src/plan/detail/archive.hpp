#pragma once
// The planners' archive of the best candidates their fast score passed (planner.cpp,
// chain_planner.cpp).

#include <algorithm>
#include <cstddef>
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

  void offer(const std::vector<double>& genes, const Score& s) {
    if (!s.feasible()) return;
    if (entries_.size() == capacity && !(s.objective < entries_.back().second)) return;
    for (const auto& e : entries_)
      if (e.first == genes) return;
    const auto at = std::upper_bound(entries_.begin(), entries_.end(), s.objective,
                                     [](double v, const auto& e) { return v < e.second; });
    entries_.insert(at, {genes, s.objective});
    if (entries_.size() > capacity) entries_.pop_back();
  }
  const std::vector<std::pair<std::vector<double>, double>>& entries() const { return entries_; }

 private:
  std::vector<std::pair<std::vector<double>, double>> entries_;
};

}  // namespace riskpath::detail
