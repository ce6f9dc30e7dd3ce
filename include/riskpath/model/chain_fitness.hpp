#pragma once
// The fitness of a knot chain past several risks (docs/model.md §12), on a straight global path or
// in the Frenet frame of a road that bends (§13): the summed field of every risk, every limit over
// the whole chain in the plane, and clearance from every risk's keep-out circle.

#include <vector>

#include "riskpath/geometry/knot_chain.hpp"
#include "riskpath/model/fitness.hpp"
#include "riskpath/model/problem.hpp"
#include "riskpath/optimize/optimizer.hpp"

namespace riskpath {

/// The chain's free variables: one offset per inner knot, one shape per segment, the exit's length.
struct ChainParams {
  std::vector<double> offsets_m;      ///< lateral offset at each inner knot, m (> 0 left)
  std::vector<SegmentShape> shapes;   ///< one per segment: offsets_m.size() + 1
  double exit_length_m = 0.0;         ///< from the last inner knot back to the global path, m, > 0
};

/// The margins of ChainFitness::score that hold a limit, [0, chain_margins); a local optimiser
/// follows these.
inline constexpr std::size_t chain_margins = 26;
/// Past them, where the chain starts off the global path (a start state) within a corridor: how
/// far the first segment's P1 or P2 lies beyond the corridor (m, as a share of its width, at
/// least 1 m); the knots' offsets are the genes' bounds, and P0 is where the vehicle is.
inline constexpr std::size_t start_corridor_margin = chain_margins;

/// Wires a problem with one or more risks into a fitness over ChainParams: an inner knot at each
/// risk's abscissa (its arc length along a road that bends; a cluster of risks spanning at most a
/// quarter of the vehicle's least turning radius 1 / k_max along it shares one, at their mean), the chain from the
/// start on the global path through them and back onto it `exit_length_m` past the last. A start
/// heading psi moves the first knot to at least 3 sin|psi| / k_max along the global path, where
/// the path can be parallel to it again.
class ChainFitness {
 public:
  /// Validates the problem (validate(PlanningProblem)). The chain starts at the problem's start
  /// state: the first knot at its offset, the first segment with its heading and curvature.
  explicit ChainFitness(const PlanningProblem& problem);

  const PlanningProblem& problem() const { return problem_; }
  double max_curvature() const { return k_max_; }         ///< the vehicle's k_max, 1/m
  const std::vector<double>& knot_x_m() const { return knot_x_; }  ///< inner knots' abscissae, m
  /// Whether the score's start_corridor_margin holds a limit: a corridor, and a start that turns
  /// (heading or curvature), so that the first segment's P1 and P2 leave the first knot's offset.
  bool holds_start_in_corridor() const { return problem_.corridor && !start_.along_the_road(); }
  /// The chain of `params`; Throws Error where their sizes do not match the knots.
  KnotChain chain(const ChainParams& params) const;
  /// Complete report: exact extremes, the summed risk integral, every broken limit.
  Evaluation evaluate(const ChainParams& params) const;
  /// The optimiser's view of genes (to_genes): risk and graded violation from samples of each
  /// segment (Gauss-Legendre nodes for the risk, a uniform grid refined at its extremes for the
  /// limits). Margins: [0, 8) the curvature and [8, 16) the heading of the segments, grouped into
  /// at most 8 runs of neighbours; [16, 24) the clearance of the risks, grouped likewise; [24]
  /// the order of the shares; [25] the steering rate (-1 where the vehicle has no limit);
  /// [start_corridor_margin] as it says; the rest -1 (chain_margins).
  Score score(const std::vector<double>& genes) const;
  /// Offsets within the corridor (default |h| <= x tan(max heading) at each knot), shares in
  /// [0, 1], the exit within (0, the last inner knot's abscissa] (from a start off the global
  /// path, at least 4 / k_max and 2 h / tan(max heading) for the widest offset h the knots can
  /// reach: room to turn back when replanning on an avoidance curve), and before a road's end.
  const Bounds& bounds() const { return bounds_; }
  ChainParams to_params(const std::vector<double>& genes) const;
  /// Genes: the offsets, then each shape's four shares, then the exit length.
  std::vector<double> to_genes(const ChainParams& params) const;

 private:
  std::vector<Knot> knots(const ChainParams& params) const;  // chain()'s knots; throws as chain()
  const Road* road() const { return problem_.road ? &*problem_.road : nullptr; }
  double field_at(Vec2 p) const;  // the summed field at p (path frame)
  double corridor_excess(Vec2 p) const;  // how far p lies beyond the corridor, m (<= 0 within)
  // The report's metrics and each risk's least distance on a road: dense samples of each segment
  // mapped to the plane, every lobe refined; the risk and length by composite Gauss-Legendre.
  void dense_report(const KnotChain& chain, PathMetrics& m, std::vector<double>& distances) const;

  PlanningProblem problem_;
  ChainStart start_;  // the problem's start state, with the road's curvature there
  double k_max_;
  std::vector<double> knot_x_;
  std::vector<double> radius_;       // each risk's keep-out radius, m
  std::vector<double> field_scale_;  // each risk's field at its centre: A, times exp(alpha R) for the edge convention
  Bounds bounds_;
};

}  // namespace riskpath
