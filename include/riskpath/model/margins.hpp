#pragma once
// The layout of the avoidance path's score margins (Fitness::score, Score::margins).

#include <cstddef>

#include "riskpath/optimize/optimizer.hpp"

namespace riskpath {

/// The layout of Fitness::score's margins (Score::margins), each <= 0 inside its limit:
/// [0] the curvature where the path turns left and [1] where it turns right, as shares of k_max;
/// [2] the heading, as a share of its limit; [3] the clearance, 1 - distance / R_V; [4] Fit4's
/// order (the least gap it needs minus the smallest gap, as a share of x5 - x0); then, in each of
/// `margin_windows` equal windows of Q1's u, [5, 15) the largest |k| / k_max - 1 and [15, 25) the
/// largest tan(heading / 2) / tan(limit / 2) - 1 (smooth, monotone in the heading, and finite past
/// 90 deg); [25] the steering rate, as a share of its limit, and [26, 36) the largest in each
/// window (all -1 where the vehicle has no limit). An optimal path can hold several curvature,
/// heading or steering-rate peaks at the limit at once; the largest of them alone has a kink
/// wherever the largest one changes, where a local optimiser stalls, and one margin per window
/// does not.
inline constexpr std::size_t primary_margins = 5;
inline constexpr std::size_t margin_windows = 10;
inline constexpr std::size_t first_curvature_window = primary_margins;
inline constexpr std::size_t first_heading_window = first_curvature_window + margin_windows;
inline constexpr std::size_t steer_rate_margin = first_heading_window + margin_windows;
inline constexpr std::size_t first_steer_window = steer_rate_margin + 1;
static_assert(first_steer_window + margin_windows == std::tuple_size_v<Margins>);

/// The margins a local optimiser follows on a problem: every one but the steering rate's and its
/// windows where the vehicle has no steering-rate limit (`has_steer_rate_limit`); `limits_only`:
/// the five limits' (and the steering rate's) only, not the windows.
inline MarginSet followed_margins(bool has_steer_rate_limit, bool limits_only) {
  MarginSet set;
  for (std::size_t i = 0; i < (limits_only ? primary_margins : steer_rate_margin); ++i) set.set(i);
  set.set(steer_rate_margin, has_steer_rate_limit);
  for (std::size_t w = 0; w < margin_windows; ++w) set.set(first_steer_window + w, has_steer_rate_limit && !limits_only);
  return set;
}

}  // namespace riskpath
