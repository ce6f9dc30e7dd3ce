// Randomized property sweep (issue #7, docs/reliability.md): random valid scenarios, each planned
// and independently re-checked. `riskpath_sweep --count N --seed S [--start I] [--iga-share P]
// [--chain] [--verbose]`; scenario i of seed S is the same on every machine, so a failure is reproduced by
// `--seed S --start i --count 1`. Exits 1 on any violation and prints the failing scenario as YAML.
//
// Per scenario: the YAML goes through parse_scenario (so the parser and the frame transform are
// exercised too); a scenario validate() rejects must fail with riskpath::Error and is counted as
// rejected. Otherwise it is planned (the default `fast`, or `iga` at a small budget for a share),
// and then:
//  - planned: P0 at the start state (offset, heading, curvature to 1e-9); 20001 samples per
//    quintic: |k| <= k_max (1 + 1e-9), |heading| <= limit (1 + 1e-9), distance > R_V, the
//    steering rate within its limit (1 + 1e-9) where the vehicle has one; the control points ordered and h within the corridor; the reported exact
//    extrema agree with the samples (never less extreme than them); the risk agrees with an
//    independent composite Simpson integral within 1e-6 relative; every metric finite;
//  - infeasible: at least one reason, violations in the evaluation, and the argument of
//    infeasibility_argument where it proves one; planned: no such argument (a proof it contradicts);
//  - both: the result JSON (plan_to_json) holds no null (a NaN or infinity) and no non-finite
//    number; a plan takes less than 10 s (30 s under AddressSanitizer); 1 in 50 is planned twice
//    and must be bit-identical.
// `--chain`: random scenarios of several risks (some with their own keep-out radius), on straight
// and bending roads (global_path), with and without a corridor, planned by plan_chain and checked
// likewise: the chain starts on the path and rejoins it; 4001 samples per segment, mapped through
// the road where it bends (Road::map, itself tested against finite differences in test_road):
// |k| <= k_max, |heading from the road| <= limit, every risk's distance > its keep-out radius, the
// offset within the corridor (each 1e-9 relative); the report never less extreme than the samples;
// the risk (the summed field) within 1e-6 of an independent Simpson integral; infeasible results
// carry reasons; the JSON (chain_plan_to_json) no null; 1 in 10 planned twice, bit-identical.
// A scenario still running after 120 s ends the sweep at once (exit 3), naming it: a plan that
// never returns would otherwise hold CTest until its timeout without a word of which one.

#include <chrono>
#include <condition_variable>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <numbers>
#include <random>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "detail/random.hpp"
#include "riskpath/geometry/avoidance_path.hpp"
#include "riskpath/error.hpp"
#include "riskpath/model/infeasibility.hpp"
#include "riskpath/model/chain_fitness.hpp"
#include "riskpath/plan/chain_planner.hpp"
#include "riskpath/plan/planner.hpp"
#include "riskpath/io/result_io.hpp"
#include "riskpath/io/scenario.hpp"

namespace {

using namespace riskpath;
constexpr double deg = std::numbers::pi / 180.0;
constexpr int samples = 20000;  // intervals per quintic: 20001 samples
// A plan takes less than 10 s: a bound on runaway work, not a speed target (benchmarks hold
// those). Under AddressSanitizer (scripts/reliability: -O1 and instrumented) the same work takes
// longer: the chain sweep's slowest plan, 4.7 s here, took 10.7 s there; the bound is 3 times.
#if defined(__SANITIZE_ADDRESS__)
constexpr double max_plan_ms = 3 * 10000.0;
#else
constexpr double max_plan_ms = 10000.0;
#endif
constexpr auto max_scenario_time = std::chrono::seconds(120);

struct Options {
  std::uint64_t count = 10000;
  std::uint64_t seed = 1;
  std::uint64_t start = 0;
  double iga_share = 0.15;
  bool verbose = false;
  bool chain = false;  // --chain: the chain's scenarios (several risks, bending roads)
};

/// The project's generator (detail/random.hpp) with the draws the sweep needs.
class Draw : public detail::Random {
 public:
  using detail::Random::Random;
  using detail::Random::uniform;
  double log_uniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  int integer(int lo, int hi) { return lo + static_cast<int>(uniform(0.0, 1.0) * (hi - lo + 1)); }
};

/// Random scenario i of `seed`, as YAML text. The risk is drawn in the path frame and written in
/// the user's frame (random start and heading).
std::string random_scenario(std::uint64_t seed, std::uint64_t i, double iga_share) {
  Draw d(seed * 0x9E3779B97F4A7C15ull + i);
  const double sx = d.uniform(-1000, 1000), sy = d.uniform(-1000, 1000);
  const double heading = d.chance(0.3) ? 0.0 : d.uniform(-360, 360);
  const double rx = d.chance(0.05) ? d.uniform(-5, 0.5) : d.log_uniform(0.5, 80.0);  // a few behind/abreast
  const double ry = d.chance(0.3) ? 0.0 : d.uniform(-15, 15);
  const double c = std::cos(heading * deg), s = std::sin(heading * deg);
  std::string y = fmt::format("frame: local\nstart: [{:.17g}, {:.17g}]\nheading_deg: {:.17g}\n", sx, sy, heading);
  y += fmt::format("risks:\n  - position: [{:.17g}, {:.17g}]\n    peak: {:.17g}\n    decay: {:.17g}\n",
                   sx + c * rx - s * ry, sy + s * rx + c * ry, d.log_uniform(0.01, 10.0), d.log_uniform(0.001, 1.0));
  y += fmt::format("risk_distance: {}\n", d.chance(0.5) ? "edge" : "center");
  if (d.chance(0.3)) {
    const double left = d.chance(0.15) ? 0.0 : d.uniform(0.0, 15.0);
    const double right = d.chance(0.15) ? 0.0 : d.uniform(0.0, 15.0);
    y += fmt::format("corridor: {{left_m: {:.17g}, right_m: {:.17g}}}\n", left, right);
  }
  y += fmt::format("vehicle:\n  wheelbase_m: {:.17g}\n", d.uniform(0.5, 6.0));
  if (d.chance(0.5)) {
    y += fmt::format("  max_lateral_accel_g: {:.17g}\n", d.uniform(0.05, 1.0));
    if (d.chance(0.3)) y += "  gravity_mps2: 10\n";
  } else {
    y += fmt::format("  max_lateral_accel_mps2: {:.17g}\n", d.uniform(0.5, 10.0));
  }
  y += fmt::format("  speed_mps: {:.17g}\n  radius_m: {:.17g}\n", d.log_uniform(0.5, 25.0), d.log_uniform(0.2, 5.0));
  if (d.chance(0.6)) y += fmt::format("  max_heading_deg: {:.17g}\n", d.uniform(5.0, 85.0));
  if (d.chance(0.5)) y += fmt::format("  curvature_model: {}\n", d.chance(0.5) ? "paper" : "lateral_accel");
  if (d.chance(0.4)) y += fmt::format("  max_steer_deg: {:.17g}\n", d.uniform(2.0, 85.0));
  if (d.chance(0.1)) y += fmt::format("  max_curvature: {:.17g}\n", d.log_uniform(0.005, 2.0));
  const std::size_t vehicle_end = y.size();
  const std::uint64_t plan_seed = d.bits() >> 1;
  if (d.chance(iga_share)) {
    y += fmt::format("optimizer: {{algorithm: iga, population: {}, generations: {}, seed: {}}}\n", d.integer(4, 30),
                     d.integer(1, 30), plan_seed);
  } else {
    y += fmt::format("optimizer: {{seed: {}}}\n", plan_seed);
  }
  // Drawn last, so that the draws above (and the scenarios of earlier sweeps) stay as they were.
  if (d.chance(0.15)) y.insert(vehicle_end, fmt::format("  max_steer_rate_deg_s: {:.17g}\n", d.log_uniform(5.0, 500.0)));
  if (d.chance(0.15)) {
    y += fmt::format("start_state: {{offset_m: {:.17g}, heading_deg: {:.17g}, curvature: {:.17g}}}\n", d.uniform(-3, 3),
                     d.uniform(-40, 40), d.uniform(-0.3, 0.3));
  }
  return y;
}

/// Composite Simpson over u of P_risk(B(u)) |B'(u)| for one quintic.
double simpson_risk(const BezierCurve& q, const PlanningProblem& p) {
  const double scale =
      p.risks.front().peak * (p.risk_distance == RiskDistance::edge ? std::exp(p.risks.front().decay * p.vehicle.radius_m) : 1.0);
  const auto f = [&](double u) {
    return scale * std::exp(-p.risks.front().decay * distance(q.point(u), p.risks.front().position)) * q.speed(u);
  };
  double sum = f(0.0) + f(1.0);
  for (int i = 1; i < samples; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(static_cast<double>(i) / samples);
  return sum / (3.0 * samples);
}

/// Every problem with the JSON: nulls (non-finite numbers) and non-finite floats, by path.
void check_json(const nlohmann::json& j, const std::string& at, std::vector<std::string>& problems) {
  // null stands for a non-finite number, except in the history, where it marks a generation
  // without a feasible candidate (README, result keys).
  if (j.is_null() && at.rfind(".optimizer.history[", 0) != 0) problems.push_back(fmt::format("result JSON: null at {}", at));
  if (j.is_number_float() && !std::isfinite(j.get<double>())) problems.push_back(fmt::format("result JSON: non-finite at {}", at));
  if (j.is_object())
    for (const auto& [key, value] : j.items()) check_json(value, at + "." + key, problems);
  if (j.is_array()) {
    std::size_t k = 0;
    for (const auto& value : j) {
      // Waypoint arrays are long: check every element, name only the index.
      check_json(value, fmt::format("{}[{}]", at, k++), problems);
    }
  }
}

/// The checks every result takes, of the paper's planner or the chain's: its plan time; where
/// infeasible, its reasons and violations.
template <class Result>
void check_outcome(const Result& r, std::vector<std::string>& bad) {
  if (!(r.runtime_ms < max_plan_ms)) bad.push_back(fmt::format("plan took {} ms", r.runtime_ms));
  if (r.status != PlanStatus::infeasible) return;
  if (r.reasons.empty()) bad.push_back("infeasible without reasons");
  if (r.evaluation.violations.empty()) bad.push_back("infeasible, yet the evaluation has no violations");
}

std::vector<std::string> check_plan(const Scenario& sc, const PlanResult& r) {
  std::vector<std::string> bad;
  const PlanningProblem& p = sc.problem;
  const Vehicle& v = p.vehicle;
  const double k_max = max_curvature(v);
  check_outcome(r, bad);
  if (r.status == PlanStatus::infeasible) {
    if (r.argument != infeasibility_argument(p).value_or("")) bad.push_back("infeasible, its argument not the problem's");
  } else {
    const PathMetrics& m = r.evaluation.metrics;
    if (!r.reasons.empty()) bad.push_back("planned, with reasons");
    if (const auto argument = infeasibility_argument(p)) bad.push_back("planned, yet the argument proves it infeasible: " + *argument);
    for (double x : {m.risk, m.length_m, m.travel_time_s, m.max_curvature, m.max_lateral_accel_mps2, m.max_heading_rad,
                     m.min_distance_m})
      if (!std::isfinite(x)) bad.push_back("planned, with a non-finite metric");
    const AvoidanceParams& a = r.params;
    const double x5 = p.risks.front().position.x;
    const AvoidancePath path = path_of(p, a);
    const StartState& state = p.start_state;
    const Vec2 p0 = path.first().point(0.0);
    const double k0 = path.first().curvature(0.0), heading0 = path.first().heading(0.0);
    if (!(std::abs(p0.y - state.offset_m) <= 1e-9 && std::abs(heading0 - state.heading_rad) <= 1e-9 &&
          std::abs(k0 - state.curvature) <= 1e-9 * (1 + std::abs(state.curvature))))
      bad.push_back(fmt::format("P0 ({}, {}), heading {} rad, curvature {} 1/m: not the start state", p0.x, p0.y, heading0, k0));
    if (!(0.0 < a.x1 && a.x1 < a.x2 && a.x3 < a.x4 && a.x4 < x5))
      bad.push_back(fmt::format("control points out of order: x1 {} x2 {} x3 {} x4 {} x5 {}", a.x1, a.x2, a.x3, a.x4, x5));
    if (p.corridor && !(a.h <= p.corridor->left_m && -a.h <= p.corridor->right_m))
      bad.push_back(fmt::format("h {} outside the corridor [-{}, {}]", a.h, p.corridor->right_m, p.corridor->left_m));
    double dense_k = 0.0, dense_heading = 0.0, dense_d = INFINITY, risk = 0.0, dense_steer = 0.0;
    for (const BezierCurve* q : {&path.first(), &path.second()}) {
      for (int i = 0; i <= samples; ++i) {
        const double u = static_cast<double>(i) / samples;
        dense_k = std::max(dense_k, std::abs(q->curvature(u)));
        dense_heading = std::max(dense_heading, std::abs(q->heading(u)));
        dense_d = std::min(dense_d, distance(q->point(u), p.risks.front().position));
        if (v.max_steer_rate_rad_s) dense_steer = std::max(dense_steer, v.speed_mps * std::abs(q->steer_change(u, v.wheelbase_m)));
      }
      risk += simpson_risk(*q, p);
    }
    if (!(dense_k <= k_max * (1 + 1e-9))) bad.push_back(fmt::format("dense max |k| {:.17g} > k_max {:.17g}", dense_k, k_max));
    if (!(dense_heading <= v.max_heading_rad * (1 + 1e-9)))
      bad.push_back(fmt::format("dense max heading {:.17g} > limit {:.17g} rad", dense_heading, v.max_heading_rad));
    if (!(dense_d > v.radius_m)) bad.push_back(fmt::format("dense min distance {:.17g} <= R_V {:.17g}", dense_d, v.radius_m));
    if (!(dense_k <= m.max_curvature * (1 + 1e-9) + 1e-12))
      bad.push_back(fmt::format("reported max |k| {:.17g} below the dense {:.17g}", m.max_curvature, dense_k));
    if (!(dense_heading <= m.max_heading_rad * (1 + 1e-9) + 1e-12))
      bad.push_back(fmt::format("reported max heading {:.17g} below the dense {:.17g}", m.max_heading_rad, dense_heading));
    if (!(dense_d >= m.min_distance_m * (1 - 1e-9) - 1e-12))
      bad.push_back(fmt::format("reported min distance {:.17g} above the dense {:.17g}", m.min_distance_m, dense_d));
    if (v.max_steer_rate_rad_s && !(dense_steer <= *v.max_steer_rate_rad_s * (1 + 1e-9)))
      bad.push_back(fmt::format("dense max steering rate {:.17g} > limit {:.17g} rad/s", dense_steer, *v.max_steer_rate_rad_s));
    if (!(dense_steer <= m.max_steer_rate_rad_s * (1 + 1e-9) + 1e-12))
      bad.push_back(fmt::format("reported max steering rate {:.17g} below the dense {:.17g}", m.max_steer_rate_rad_s, dense_steer));
    if (!(std::abs(risk - m.risk) <= 1e-6 * std::abs(risk)))
      bad.push_back(fmt::format("risk {:.17g}, independent Simpson integral {:.17g}", m.risk, risk));
  }
  check_json(plan_to_json(sc, r, OutputOptions{0.25}), "", bad);
  return bad;
}

constexpr int chain_samples = 4000;  // intervals per chain segment: 4001 samples

/// Random chain scenario i of `seed` (--chain), as YAML text: 1 to 6 risks (one alone always with
/// its own keep-out radius, so that the chain plans it), along a straight road at a random heading
/// or a bending one through 6 vertices (turns up to 35 deg each), in the user's frame.
std::string random_chain_scenario(std::uint64_t seed, std::uint64_t i) {
  Draw d(seed * 0xC2B2AE3D27D4EB4Full + i + 1);
  const double sx = d.uniform(-500, 500), sy = d.uniform(-500, 500);
  double heading = d.uniform(-180, 180) * deg;
  const bool bends = d.chance(0.4);
  std::vector<Vec2> vertices{{sx, sy}};
  std::string y = fmt::format("frame: local\nstart: [{:.17g}, {:.17g}]\n", sx, sy);
  if (bends) {
    y += "global_path:\n";
    for (int k = 0; k < 6; ++k) {
      if (k > 0) heading += d.uniform(-35, 35) * deg;
      const double length = d.uniform(15, 40);
      vertices.push_back(vertices.back() + length * Vec2{std::cos(heading), std::sin(heading)});
    }
    for (const Vec2& v : vertices) y += fmt::format("  - [{:.17g}, {:.17g}]\n", v.x, v.y);
  } else {
    y += fmt::format("heading_deg: {:.17g}\n", heading / deg);
    vertices.push_back(vertices.back() + 1000.0 * Vec2{std::cos(heading), std::sin(heading)});
  }
  // A station s and offset o on the polyline, in the plane.
  const auto at = [&](double s, double o) {
    for (std::size_t k = 0; k + 1 < vertices.size(); ++k) {
      const Vec2 a = vertices[k], b = vertices[k + 1], ab = b - a;
      const double length = std::hypot(ab.x, ab.y);
      if (s <= length || k + 2 == vertices.size()) {
        const Vec2 t = (1.0 / length) * ab;
        return a + s * t + o * Vec2{-t.y, t.x};
      }
      s -= length;
    }
    return vertices.back();
  };
  const int count = d.chance(0.15) ? 1 : d.integer(2, 6);
  double s = 0.0;
  y += "risks:\n";
  for (int k = 0; k < count; ++k) {
    s += d.uniform(k == 0 ? 8.0 : 3.0, 20.0);
    const Vec2 r = at(s, d.chance(0.2) ? 0.0 : d.uniform(-8, 8));
    y += fmt::format("  - {{position: [{:.17g}, {:.17g}], peak: {:.17g}, decay: {:.17g}", r.x, r.y, d.log_uniform(0.1, 10.0),
                     d.log_uniform(0.005, 0.5));
    if (count == 1 || d.chance(0.3)) y += fmt::format(", radius_m: {:.17g}", d.uniform(0.5, 4.0));
    y += "}\n";
  }
  y += fmt::format("risk_distance: {}\n", d.chance(0.5) ? "edge" : "center");
  if (d.chance(0.3)) y += fmt::format("corridor: {{left_m: {:.17g}, right_m: {:.17g}}}\n", d.uniform(2, 15), d.uniform(2, 15));
  y += fmt::format("vehicle:\n  wheelbase_m: {:.17g}\n  max_lateral_accel_g: {:.17g}\n", d.uniform(1.0, 4.0), d.uniform(0.2, 0.8));
  y += fmt::format("  speed_mps: {:.17g}\n  radius_m: {:.17g}\n", d.log_uniform(1.0, 12.0), d.uniform(0.3, 3.0));
  if (d.chance(0.6)) y += fmt::format("  max_heading_deg: {:.17g}\n", d.uniform(20.0, 70.0));
  if (d.chance(0.5)) y += fmt::format("  curvature_model: {}\n", d.chance(0.5) ? "paper" : "lateral_accel");
  y += fmt::format("optimizer: {{seed: {}}}\n", d.bits() >> 1);
  return y;
}

/// One sample of a chain's segment in the plane: position, |dP/du|, signed curvature, heading
/// from the global path (the road's direction where it bends), offset from it.
struct ChainPoint {
  Vec2 position;
  double speed = 0.0, curvature = 0.0, heading = 0.0, offset = 0.0;
};

ChainPoint chain_point(const BezierCurve& q, const BezierCurve& dq, const std::optional<Road>& road, double u) {
  const Vec2 b = q.point(u), b1 = q.derivative(u), b2 = q.second_derivative(u);
  if (!road) return {b, std::hypot(b1.x, b1.y), q.curvature(u), std::atan2(b1.y, b1.x), b.y};
  const Vec2 b3 = dq.second_derivative(u);
  FrenetJet jet;
  jet.s[0] = b.x, jet.s[1] = b1.x, jet.s[2] = b2.x, jet.s[3] = b3.x;
  jet.d[0] = b.y, jet.d[1] = b1.y, jet.d[2] = b2.y, jet.d[3] = b3.y;
  const CartesianJet c = road->map(jet);
  return {c.position, c.speed, c.curvature, c.relative_heading_rad, b.y};
}

std::vector<std::string> check_chain_plan(const Scenario& sc, const ChainPlanResult& r) {
  std::vector<std::string> bad;
  const PlanningProblem& p = sc.problem;
  const Vehicle& v = p.vehicle;
  const double k_max = max_curvature(v);
  check_outcome(r, bad);
  if (r.status == PlanStatus::planned) {
    const PathMetrics& m = r.evaluation.metrics;
    if (!r.reasons.empty()) bad.push_back("planned, with reasons");
    const KnotChain chain = ChainFitness(p).chain(r.params);
    const std::vector<BezierCurve>& segments = chain.segments();
    const Vec2 p0 = segments.front().point(0.0), p5 = segments.back().point(1.0);
    if (!(std::abs(p0.x) <= 1e-9 && std::abs(p0.y) <= 1e-9)) bad.push_back(fmt::format("the chain starts at ({}, {}), not the start", p0.x, p0.y));
    if (!(std::abs(p5.y) <= 1e-9)) bad.push_back(fmt::format("the chain ends {} m off the global path", p5.y));
    double dense_k = 0.0, dense_heading = 0.0, risk = 0.0;
    bool in_corridor = true;
    std::vector<double> dense_d(p.risks.size(), INFINITY);
    for (const BezierCurve& q : segments) {
      const BezierCurve dq = q.derivative_curve();
      double sum = 0.0;
      for (int i = 0; i <= chain_samples; ++i) {
        const double u = static_cast<double>(i) / chain_samples;
        const ChainPoint c = chain_point(q, dq, p.road, u);
        dense_k = std::max(dense_k, std::abs(c.curvature));
        dense_heading = std::max(dense_heading, std::abs(c.heading));
        if (p.corridor && !(c.offset <= p.corridor->left_m * (1 + 1e-9) && -c.offset <= p.corridor->right_m * (1 + 1e-9)))
          in_corridor = false;
        double field = 0.0;
        for (std::size_t k = 0; k < p.risks.size(); ++k) {
          const RiskPoint& risk_point = p.risks[k];
          const double keep_out = risk_point.radius_m.value_or(v.radius_m), dist = distance(c.position, risk_point.position);
          dense_d[k] = std::min(dense_d[k], dist);
          const double scale = risk_point.peak * (p.risk_distance == RiskDistance::edge ? std::exp(risk_point.decay * keep_out) : 1.0);
          field += scale * std::exp(-risk_point.decay * dist);
        }
        sum += (i == 0 || i == chain_samples ? 1.0 : i % 2 ? 4.0 : 2.0) * field * c.speed;
      }
      risk += sum / (3.0 * chain_samples);
    }
    if (!(dense_k <= k_max * (1 + 1e-9))) bad.push_back(fmt::format("dense max |k| {:.17g} > k_max {:.17g}", dense_k, k_max));
    if (!(dense_heading <= v.max_heading_rad * (1 + 1e-9)))
      bad.push_back(fmt::format("dense max heading {:.17g} > limit {:.17g} rad", dense_heading, v.max_heading_rad));
    if (!in_corridor) bad.push_back("the chain leaves the corridor");
    for (std::size_t k = 0; k < p.risks.size(); ++k) {
      const double keep_out = p.risks[k].radius_m.value_or(v.radius_m);
      if (!(dense_d[k] > keep_out))
        bad.push_back(fmt::format("dense min distance to risks[{}] {:.17g} <= its keep-out {:.17g}", k, dense_d[k], keep_out));
    }
    // The report's min_distance_m is the distance to the risk whose keep-out circle is nearest
    // (it does not name which): some risk k whose samples come no nearer than it, with no more
    // room to k's circle than the samples' least room to any.
    double dense_room = INFINITY;
    for (std::size_t k = 0; k < p.risks.size(); ++k) dense_room = std::min(dense_room, dense_d[k] - p.risks[k].radius_m.value_or(v.radius_m));
    bool room_reported = false;
    for (std::size_t k = 0; k < p.risks.size(); ++k) {
      const double keep_out = p.risks[k].radius_m.value_or(v.radius_m);
      room_reported = room_reported || (m.min_distance_m <= dense_d[k] * (1 + 1e-9) + 1e-12 &&
                                        m.min_distance_m - keep_out <= dense_room + 1e-9 * (1.0 + std::abs(dense_room)));
    }
    if (!(dense_k <= m.max_curvature * (1 + 1e-9) + 1e-12))
      bad.push_back(fmt::format("reported max |k| {:.17g} below the dense {:.17g}", m.max_curvature, dense_k));
    if (!(dense_heading <= m.max_heading_rad * (1 + 1e-9) + 1e-12))
      bad.push_back(fmt::format("reported max heading {:.17g} below the dense {:.17g}", m.max_heading_rad, dense_heading));
    if (!room_reported)
      bad.push_back(fmt::format("reported min distance {:.17g}: more room than the dense least, {:.17g} m", m.min_distance_m, dense_room));
    if (!(std::abs(risk - m.risk) <= 1e-6 * std::abs(risk)))
      bad.push_back(fmt::format("risk {:.17g}, independent Simpson integral {:.17g}", m.risk, risk));
  }
  check_json(chain_plan_to_json(sc, r, OutputOptions{0.25}), "", bad);
  return bad;
}

bool same_chain(const ChainPlanResult& a, const ChainPlanResult& b) {
  const auto shares = [](const ChainParams& p) {
    std::vector<double> v;
    for (const SegmentShape& s : p.shapes) v.insert(v.end(), {s.p1, s.p2, s.p3, s.p4});
    return v;
  };
  return a.status == b.status && a.params.offsets_m == b.params.offsets_m && shares(a.params) == shares(b.params) &&
         a.params.exit_length_m == b.params.exit_length_m && a.optimizer.evaluations == b.optimizer.evaluations;
}

bool same(const PlanResult& a, const PlanResult& b) {
  return a.status == b.status && a.params.x1 == b.params.x1 && a.params.x2 == b.params.x2 && a.params.x3 == b.params.x3 &&
         a.params.x4 == b.params.x4 && a.params.h == b.params.h &&
         a.evaluation.metrics.risk == b.evaluation.metrics.risk && a.optimizer.evaluations == b.optimizer.evaluations;
}

int usage(const char* why) {
  std::fprintf(stderr, "riskpath_sweep: %s\nusage: riskpath_sweep [--count N] [--seed S] [--start I] [--iga-share P] [--chain] [--verbose]\n", why);
  return 2;
}

/// Scenario i of the sweep `o` asks for, as YAML text.
std::string scenario_text(const Options& o, std::uint64_t i) {
  return o.chain ? random_chain_scenario(o.seed, i) : random_scenario(o.seed, i, o.iga_share);
}

/// "scenario i of seed S (the command that runs it alone)".
std::string scenario_name(const Options& o, std::uint64_t i) {
  std::string command = fmt::format("riskpath_sweep --seed {} --start {} --count 1", o.seed, i);
  if (o.chain) command += " --chain";
  if (!o.chain && o.iga_share != Options{}.iga_share) command += fmt::format(" --iga-share {}", o.iga_share);
  return fmt::format("scenario {} of seed {} ({})", i, o.seed, command);
}

/// Ends the process (exit 3) where one scenario has run for longer than `max_scenario_time`,
/// after printing which one and its YAML to stderr. Its last act neither allocates nor takes a
/// lock the planner could hold (a thread stuck inside malloc may hold the allocator's): the
/// message is made when the scenario begins and written with write(2).
class Watchdog {
 public:
  explicit Watchdog(const Options& options) : options_(options), thread_([this] { watch(); }) {}
  ~Watchdog() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    wake_.notify_one();
    thread_.join();
  }
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;

  /// Scenario `index`, whose text is `yaml`, starts now.
  void begin(std::uint64_t index, const std::string& yaml) {
    std::string message = fmt::format("riskpath_sweep: {} still running after {} s:\n--- scenario YAML ---\n{}---\n",
                                      scenario_name(options_, index), max_scenario_time.count(), yaml);
    const std::lock_guard<std::mutex> lock(mutex_);
    message_.swap(message);
    started_ = Clock::now();
    running_ = true;
  }

 private:
  using Clock = std::chrono::steady_clock;

  void watch() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!wake_.wait_for(lock, std::chrono::seconds(1), [this] { return done_; })) {
      if (!running_ || Clock::now() - started_ < max_scenario_time) continue;
      for (std::size_t at = 0; at < message_.size();) {
        const ssize_t n = ::write(STDERR_FILENO, message_.data() + at, message_.size() - at);
        if (n <= 0) break;
        at += static_cast<std::size_t>(n);
      }
      std::_Exit(3);
    }
  }

  const Options& options_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false, running_ = false;
  std::string message_;  // what is printed should the scenario run too long
  Clock::time_point started_;
  std::thread thread_;  // last: starts once the rest is set
};

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int k = 1; k < argc; ++k) {
    const std::string_view a = argv[k];
    const auto value = [&]() -> const char* { return k + 1 < argc ? argv[++k] : nullptr; };
    const char* v = nullptr;
    if (a == "--verbose" || a == "--chain") {
      (a == "--chain" ? o.chain : o.verbose) = true;
      continue;
    }
    if (a != "--count" && a != "--seed" && a != "--start" && a != "--iga-share") return usage("unknown option");
    if (!(v = value())) return usage("missing value");
    char* end = nullptr;
    if (a == "--iga-share") {
      o.iga_share = std::strtod(v, &end);
    } else {
      const std::uint64_t n = std::strtoull(v, &end, 10);
      (a == "--count" ? o.count : a == "--seed" ? o.seed : o.start) = n;
    }
    if (!end || *end != '\0') return usage("not a number");
  }

  const auto t0 = std::chrono::steady_clock::now();
  std::uint64_t planned = 0, infeasible = 0, rejected = 0, iga = 0, failures = 0, repeats = 0;
  double slowest_ms = 0.0;
  Watchdog watchdog(o);
  for (std::uint64_t i = o.start; i < o.start + o.count; ++i) {
    const std::string yaml = scenario_text(o, i);
    watchdog.begin(i, yaml);
    std::vector<std::string> bad;
    try {
      Scenario sc;
      try {
        sc = parse_scenario(yaml, fmt::format("sweep-{}-{}", o.seed, i));
      } catch (const Error& e) {
        ++rejected;  // validate() rejects it (risk behind, too close, ...): the documented Error
        if (o.verbose) std::fprintf(stderr, "scenario %llu rejected: %s\n", static_cast<unsigned long long>(i), e.what());
        continue;
      }
      // Plans the scenario, checks the result, and every `every`th scenario plans it again.
      const auto run = [&](const auto& plan_it, const auto& check, const auto& same_as, std::uint64_t every) {
        const auto r = plan_it();
        slowest_ms = std::max(slowest_ms, r.runtime_ms);
        (r.status == PlanStatus::planned ? planned : infeasible) += 1;
        bad = check(sc, r);
        if (i % every == 0) {
          ++repeats;
          if (!same_as(r, plan_it())) bad.push_back("the same seed planned twice differs");
        }
      };
      if (o.chain) {
        run([&] { return plan_chain(sc.problem, sc.optimizer); }, check_chain_plan, same_chain, 10);
      } else {
        if (sc.optimizer.algorithm == Algorithm::iga) ++iga;
        run([&] { return plan(sc.problem, sc.optimizer); }, check_plan, same, 50);
      }
    } catch (const std::exception& e) {
      bad.push_back(fmt::format("exception: {}", e.what()));
    } catch (...) {
      bad.push_back("unknown exception");
    }
    if (!bad.empty()) {
      ++failures;
      std::printf("VIOLATION in %s:\n", scenario_name(o, i).c_str());
      for (const std::string& b : bad) std::printf("  - %s\n", b.c_str());
      std::printf("--- scenario YAML ---\n%s---\n", yaml.c_str());
      std::fflush(stdout);
      if (failures >= 20) break;
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "riskpath_sweep: seed %llu, scenarios %llu..%llu: %llu planned, %llu infeasible (with reasons), %llu rejected by "
      "validation; %llu with iga; %llu re-planned for determinism; slowest plan %.1f ms; %.1f s; %llu violations\n",
      static_cast<unsigned long long>(o.seed), static_cast<unsigned long long>(o.start),
      static_cast<unsigned long long>(o.start + o.count - 1), static_cast<unsigned long long>(planned),
      static_cast<unsigned long long>(infeasible), static_cast<unsigned long long>(rejected),
      static_cast<unsigned long long>(iga), static_cast<unsigned long long>(repeats), slowest_ms, seconds,
      static_cast<unsigned long long>(failures));
  return failures == 0 ? 0 : 1;
}
