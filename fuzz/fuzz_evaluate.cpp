// libFuzzer target: Fitness::evaluate and Fitness::score on arbitrary numbers. The bytes decode
// into a PlanningProblem's numbers (risk, field, vehicle, convention, corridor) and the five free
// variables; each number is either a raw IEEE double (any bit pattern: NaN, inf, 1e308, denormals)
// or, more often, a value drawn from a physically sensible range, so that the fuzzer reaches the
// feasible region too. Rules:
//  - constructing Fitness either succeeds or throws riskpath::Error (never anything else);
//  - evaluate and score throw nothing but riskpath::Error, and return no NaN;
//  - a feasible evaluation has finite metrics and passes a dense, independent re-check
//    (20001 samples per quintic: |k| <= k_max (1 + 1e-9), |heading| <= limit (1 + 1e-9),
//    distance >= R_V (1 - 1e-9));
//  - a score that calls a candidate feasible is not contradicted by the exact evaluation by more
//    than 1e-6 relative (the planner re-checks with evaluate, so this guards the fast scorer).

#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <utility>
#include <vector>

#include "riskpath/geometry/avoidance_path.hpp"
#include "riskpath/error.hpp"
#include "riskpath/model/fitness.hpp"

namespace {

using namespace riskpath;

void print(const char* what, const PlanningProblem& p, const AvoidanceParams& a) {
  std::fprintf(stderr,
               "fuzz_evaluate: %s\n  risk (%.17g, %.17g) peak %.17g decay %.17g distance %d\n"
               "  vehicle L %.17g a %.17g v %.17g R %.17g heading %.17g steer %.17g model %d k_max %s%.17g\n"
               "  corridor %d (%.17g, %.17g)\n  params x1 %.17g x2 %.17g x3 %.17g x4 %.17g h %.17g\n",
               what, p.risks.front().position.x, p.risks.front().position.y, p.risks.front().peak, p.risks.front().decay, static_cast<int>(p.risk_distance),
               p.vehicle.wheelbase_m, p.vehicle.max_lateral_accel_mps2, p.vehicle.speed_mps, p.vehicle.radius_m,
               p.vehicle.max_heading_rad, p.vehicle.max_steer_rad, static_cast<int>(p.vehicle.curvature_model),
               p.vehicle.max_curvature ? "given " : "", p.vehicle.max_curvature.value_or(0.0),
               p.corridor.has_value(), p.corridor ? p.corridor->left_m : 0.0, p.corridor ? p.corridor->right_m : 0.0,
               a.x1, a.x2, a.x3, a.x4, a.h);
}

[[noreturn]] void fail(const char* what, const PlanningProblem& p, const AvoidanceParams& a) {
  print(what, p, a);
  std::abort();
}

/// A number: raw bits (1 in 8), else lo + (hi - lo) * fraction.
double number(FuzzedDataProvider& in, double lo, double hi) {
  if (in.ConsumeIntegralInRange<int>(0, 7) == 0) {
    const std::uint64_t bits = in.ConsumeIntegral<std::uint64_t>();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  return lo + (hi - lo) * in.ConsumeProbability<double>();
}

bool finite_metrics(const PathMetrics& m) {
  for (double v : {m.risk, m.length_m, m.travel_time_s, m.max_curvature, m.max_lateral_accel_mps2, m.max_heading_rad,
                   m.min_distance_m})
    if (!std::isfinite(v)) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  PlanningProblem p;
  RiskPoint risk;
  risk.position = {number(in, 0.1, 60.0), number(in, -20.0, 20.0)};
  risk.peak = number(in, 0.01, 10.0);
  risk.decay = number(in, 0.001, 1.0);
  p.risks = {risk};
  p.risk_distance = in.ConsumeBool() ? RiskDistance::edge : RiskDistance::center;
  p.vehicle.wheelbase_m = number(in, 0.5, 6.0);
  p.vehicle.max_lateral_accel_mps2 = number(in, 0.5, 10.0);
  p.vehicle.speed_mps = number(in, 0.5, 20.0);
  p.vehicle.radius_m = number(in, 0.2, 5.0);
  p.vehicle.max_heading_rad = number(in, 0.05, 1.55);
  p.vehicle.max_steer_rad = number(in, 0.05, 1.55);
  p.vehicle.curvature_model = in.ConsumeBool() ? CurvatureModel::paper : CurvatureModel::lateral_accel;
  if (in.ConsumeIntegralInRange<int>(0, 3) == 0) p.vehicle.max_curvature = number(in, 0.01, 2.0);
  if (in.ConsumeBool()) p.corridor = Corridor{number(in, 0.0, 20.0), number(in, 0.0, 20.0)};
  const double xr = std::isfinite(p.risks.front().position.x) ? p.risks.front().position.x : 10.0;
  // The free variables as shares of [0, x_risk] (ordered more often than not), or raw.
  AvoidanceParams a;
  a.x1 = number(in, 0.0, 1.0) * xr;
  a.x2 = number(in, 0.0, 1.0) * xr;
  a.x3 = number(in, 0.0, 1.0) * xr;
  a.x4 = number(in, 0.0, 1.0) * xr;
  a.h = number(in, -1.0, 1.0) * xr;
  if (in.ConsumeBool()) {  // sort x1 <= x2 and x3 <= x4
    if (a.x1 > a.x2) std::swap(a.x1, a.x2);
    if (a.x3 > a.x4) std::swap(a.x3, a.x4);
  }

  // RISKPATH_FUZZ_PRINT=1: show the decoded input (to turn a crash file into a regression test).
  static const bool show = std::getenv("RISKPATH_FUZZ_PRINT") != nullptr;
  if (show) print("input", p, a);

  std::optional<Fitness> fitness;
  try {
    fitness.emplace(p);
  } catch (const Error&) {
    return 0;
  }
  const double k_max = fitness->max_curvature();
  if (!(std::isfinite(k_max) && k_max > 0.0)) fail("k_max is not a positive finite number", p, a);

  Score score;
  bool scored = false;
  try {
    score = fitness->score(Fitness::to_genes(a));
    scored = true;
  } catch (const Error&) {
  }
  if (scored && (std::isnan(score.violation) || score.violation < 0.0 || std::isnan(score.margin)))
    fail("score returned a NaN or negative violation or a NaN margin", p, a);
  if (scored && score.feasible() && !std::isfinite(score.objective)) fail("a feasible score has a non-finite risk", p, a);

  Evaluation e;
  try {
    e = fitness->evaluate(a);
  } catch (const Error&) {
    return 0;
  }
  if (std::isnan(e.violation) || e.violation < 0.0) fail("evaluate returned a NaN or negative violation", p, a);
  if (e.feasible() != (e.violation == 0.0)) fail("evaluate: violations and graded violation disagree", p, a);
  if (!e.feasible()) {
    if (scored && score.feasible()) {
      // The fast scorer passed a curve the exact report rejects: tolerated within 1e-6 relative.
      for (const Violation& v : e.violations) {
        const bool small = v.limit == "min_distance" ? v.value >= v.bound * (1 - 1e-6)
                           : v.limit == "max_curvature" || v.limit == "max_heading" ? v.value <= v.bound * (1 + 1e-6)
                                                                                    : false;
        if (!small) fail("score says feasible, evaluate finds a limit broken by more than 1e-6", p, a);
      }
    }
    return 0;
  }
  if (!finite_metrics(e.metrics)) fail("a feasible evaluation has a non-finite metric", p, a);

  // Dense, independent re-check of the reported-feasible curve.
  const AvoidancePath path(fitness->anchor(), a);
  const double heading_limit = p.vehicle.max_heading_rad;
  for (const BezierCurve* q : {&path.first(), &path.second()}) {
    for (int i = 0; i <= 20000; ++i) {
      const double u = i / 20000.0;
      const double k = std::abs(q->curvature(u));
      if (!(k <= k_max * (1 + 1e-9))) fail("feasible by evaluate, but the dense |k| exceeds k_max", p, a);
      if (!(std::abs(q->heading(u)) <= heading_limit * (1 + 1e-9)))
        fail("feasible by evaluate, but the dense heading exceeds its limit", p, a);
      if (!(distance(q->point(u), p.risks.front().position) >= p.vehicle.radius_m * (1 - 1e-9)))
        fail("feasible by evaluate, but a dense sample is inside the vehicle circle", p, a);
    }
  }
  return 0;
}
