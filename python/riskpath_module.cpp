// The Python module `riskpath` (pybind11): plan and evaluate a scenario (a file or a dict in the
// scenario schema), a Result with the plan's figures, and its waypoints as a numpy structured
// array in the path frame or the scenario's own. Bad input raises ValueError with the CLI's
// one-line message; "no feasible path" is a status. The GIL is released while planning.
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <fmt/format.h>

#include "riskpath/riskpath.hpp"

namespace py = pybind11;

namespace riskpath::python {
namespace {

/// A scenario from a path (str or os.PathLike) or a dict in the scenario schema.
Scenario scenario_of(const py::object& scenario) {
  if (py::isinstance<py::dict>(scenario)) {
    const std::string text = py::module_::import("json").attr("dumps")(scenario).cast<std::string>();
    return parse_scenario(text, "<dict>");
  }
  const std::string path = py::module_::import("os").attr("fspath")(scenario).cast<std::string>();
  return load_scenario(path);
}

/// nlohmann JSON as Python objects (through the json module: one conversion, one place).
py::object to_python(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

/// A planned or evaluated path's samples every spacing_m (output_samples of its curve or chain).
using Sampler = std::function<std::vector<PathSample>(const OutputOptions&)>;

/// One plan or evaluation of a scenario: the paper's curve, or a chain (several risks, a road).
class Result {
 public:
  Result(Scenario scenario, nlohmann::json params, Sampler sampler, Evaluation evaluation, nlohmann::json json)
      : scenario_(std::move(scenario)), params_(std::move(params)), sampler_(std::move(sampler)),
        evaluation_(std::move(evaluation)), json_(std::move(json)) {}

  std::string status() const { return json_.at("status").get<std::string>(); }
  py::object risk() const { return evaluation_.feasible() ? py::cast(evaluation_.metrics.risk) : py::none(); }
  py::object params() const { return to_python(params_); }
  py::object metrics() const { return to_python(metrics_of()); }
  py::object violations() const { return to_python(metrics_of().at("violations")); }
  py::object closest() const { return json_.contains("closest") ? to_python(json_.at("closest")) : py::none(); }
  py::object argument() const { return json_.contains("argument") ? to_python(json_.at("argument")) : py::none(); }
  py::object runtime_ms() const { return json_.contains("runtime_ms") ? to_python(json_.at("runtime_ms")) : py::none(); }
  std::string to_json() const { return json_.dump(2); }

  /// Waypoints every `spacing_m` of arc: s, x, y, yaw_rad, curvature, t_s, speed_mps (and lon_deg,
  /// lat_deg in a geodetic scenario; road_s_m, offset_m along a road that bends). frame "path":
  /// the path frame (x along the global path at the start, yaw from it); "scenario": as
  /// scenario_waypoints (io/result_io.hpp), the CLI's --frame.
  py::array waypoints(double spacing_m, const std::string& frame) const {
    if (frame != "path" && frame != "scenario")
      throw Error(fmt::format("frame = \"{}\": must be \"path\" or \"scenario\"", frame));
    const OutputOptions options{spacing_m, "spacing_m", frame == "scenario" ? WaypointFrame::scenario : WaypointFrame::path};
    const std::vector<PathSample> samples = sampler_(options);
    std::vector<ScenarioWaypoint> points;
    if (options.frame == WaypointFrame::scenario) {
      points = scenario_waypoints(scenario_, samples);
    } else {
      const double speed = scenario_.problem.vehicle.speed_mps;
      for (const PathSample& p : samples) {
        const std::optional<GeoPoint> geo = scenario_.geo ? std::optional(scenario_.geo->from_path(p.position)) : std::nullopt;
        points.push_back({p.s, p.position, p.yaw_rad(), p.curvature, p.s / speed, speed, geo, p.road});
      }
    }
    const bool geodetic = scenario_.geo.has_value(), road = scenario_.problem.road.has_value();
    std::vector<std::string> names = {"s", "x", "y", "yaw_rad", "curvature", "t_s", "speed_mps"};
    if (geodetic) names.insert(names.end(), {"lon_deg", "lat_deg"});
    if (road) names.insert(names.end(), {"road_s_m", "offset_m"});
    py::list fields;
    for (const std::string& n : names) fields.append(py::make_tuple(n, "f8"));
    py::array out(py::dtype::from_args(fields), std::vector<py::ssize_t>{static_cast<py::ssize_t>(points.size())});
    auto* r = static_cast<double*>(out.mutable_data());
    for (const ScenarioWaypoint& w : points) {
      *r++ = w.s, *r++ = w.position.x, *r++ = w.position.y, *r++ = w.yaw_rad, *r++ = w.curvature, *r++ = w.t_s, *r++ = w.speed_mps;
      if (geodetic) *r++ = w.geo->lon_deg, *r++ = w.geo->lat_deg;
      if (road) *r++ = w.road->s_m, *r++ = w.road->offset_m;
    }
    return out;
  }

 private:
  /// The path's metrics, or the closest candidate's where no path was planned.
  const nlohmann::json& metrics_of() const {
    return json_.contains("metrics") ? json_.at("metrics") : json_.at("closest").at("metrics");
  }

  Scenario scenario_;
  nlohmann::json params_;
  Sampler sampler_;
  Evaluation evaluation_;
  nlohmann::json json_;
};

/// The sampler of a chain (on the scenario's road where it bends).
Sampler chain_sampler(const Scenario& s, const ChainParams& params) {
  const auto chain = std::make_shared<const KnotChain>(ChainFitness(s.problem).chain(params));
  const std::optional<Road> road = s.problem.road;
  return [chain, road](const OutputOptions& o) { return output_samples(*chain, road, o); };
}

Sampler curve_sampler(const Scenario& s, const AvoidanceParams& params) {
  const auto path = std::make_shared<const AvoidancePath>(path_of(s.problem, params));
  return [path](const OutputOptions& o) { return output_samples(*path, o); };
}

Result plan_scenario(const py::object& scenario, std::optional<std::uint64_t> seed, std::optional<std::string> algorithm,
                     std::optional<double> time_budget_ms) {
  Scenario s = scenario_of(scenario);
  if (seed) s.optimizer.iga.seed = *seed;
  if (algorithm) {
    if (*algorithm != "fast" && *algorithm != "iga")
      throw Error(fmt::format("algorithm = \"{}\": must be \"fast\" or \"iga\"", *algorithm));
    switch_algorithm(s.optimizer, *algorithm == "fast" ? Algorithm::fast : Algorithm::iga);  // as the CLI's --algorithm
  }
  if (time_budget_ms) s.optimizer.time_budget_ms = *time_budget_ms;
  require_planner_for(s.problem, s.optimizer);
  if (needs_chain(s.problem)) {
    ChainPlanResult r;
    {
      const py::gil_scoped_release release;
      r = plan_chain(s.problem, s.optimizer);
    }
    nlohmann::json j = chain_plan_to_json(s, r, OutputOptions{});
    Sampler sampler = chain_sampler(s, r.params);
    return Result(std::move(s), chain_params_json(r.params), std::move(sampler), r.evaluation, std::move(j));
  }
  PlanResult r;
  {
    const py::gil_scoped_release release;
    r = plan(s.problem, s.optimizer);
  }
  nlohmann::json j = plan_to_json(s, r, OutputOptions{});
  Sampler sampler = curve_sampler(s, r.params);
  return Result(std::move(s), params_json(r.params), std::move(sampler), r.evaluation, std::move(j));
}

AvoidanceParams params_of(const py::object& params) {
  if (py::isinstance<py::dict>(params)) {
    const py::dict d = params.cast<py::dict>();
    const auto get = [&d](const char* key) {
      if (!d.contains(key)) throw Error(fmt::format("params.{}: missing (give x1, x2, x3, x4, h)", key));
      return d[key].cast<double>();
    };
    return {get("x1"), get("x2"), get("x3"), get("x4"), get("h")};
  }
  return Fitness::to_params(params.cast<std::vector<double>>());
}

Result evaluate_scenario(const py::object& scenario, const py::object& params) {
  Scenario s = scenario_of(scenario);
  if (needs_chain(s.problem)) {
    const ChainFitness fitness(s.problem);
    if (!py::isinstance<py::sequence>(params) || py::isinstance<py::str>(params))
      throw Error("params: the chain's genes as a sequence of numbers (each knot's offset, each segment's p1..p4, the exit length)");
    const std::vector<double> genes = params.cast<std::vector<double>>();
    for (std::size_t i = 0; i < genes.size(); ++i) {
      require_finite(fmt::format("params[{}]", i), genes[i]);
      if (!(std::abs(genes[i]) <= 1e6)) throw_field_error(fmt::format("params[{}]", i), genes[i], "must be within +-1e6 m");
    }
    const ChainParams p = fitness.to_params(genes);
    const Evaluation e = fitness.evaluate(p);
    nlohmann::json j = chain_evaluation_to_json(s, p, e, OutputOptions{});
    Sampler sampler = chain_sampler(s, p);
    return Result(std::move(s), chain_params_json(p), std::move(sampler), e, std::move(j));
  }
  const AvoidanceParams p = params_of(params);
  const Evaluation e = Fitness(s.problem).evaluate(p);
  nlohmann::json j = evaluation_to_json(s, p, e, OutputOptions{});
  Sampler sampler = curve_sampler(s, p);
  return Result(std::move(s), params_json(p), std::move(sampler), e, std::move(j));
}

}  // namespace
}  // namespace riskpath::python

PYBIND11_MODULE(riskpath, m) {
  using namespace riskpath::python;
  m.doc() = "riskpath: risk-avoidance paths for ground vehicles (Xie et al., Drones 2025)";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const riskpath::Error& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  py::class_<Result>(m, "Result", "One plan or evaluation (riskpath.plan, riskpath.evaluate).")
      .def_property_readonly("status", &Result::status, "\"ok\" or \"infeasible\"")
      .def_property_readonly("risk", &Result::risk, "the path's risk; None where infeasible")
      .def_property_readonly("params", &Result::params,
                             "x1, x2, x3, x4, h, m; a chain's offsets_m, shapes, exit_length_m (the closest candidate where infeasible)")
      .def_property_readonly("metrics", &Result::metrics, "the exact report, as the result JSON's metrics")
      .def_property_readonly("violations", &Result::violations, "the broken limits; empty where planned")
      .def_property_readonly("closest", &Result::closest, "where no path was planned: the closest candidate")
      .def_property_readonly("argument", &Result::argument, "where no path exists, proven: the proof")
      .def_property_readonly("runtime_ms", &Result::runtime_ms, "the planner's wall time, ms (plans only)")
      .def("to_json", &Result::to_json, "the CLI's result JSON")
      .def("waypoints", &Result::waypoints, py::arg("spacing_m") = 0.1, py::arg("frame") = "path",
           "numpy structured array: s, x, y, yaw_rad, curvature, t_s, speed_mps (+ lon_deg, lat_deg)");
  m.def("plan", &plan_scenario, py::arg("scenario"), py::arg("seed") = py::none(), py::arg("algorithm") = py::none(),
        py::arg("time_budget_ms") = py::none(),
        "Plans the scenario (a YAML/JSON file or a dict in the same schema). The GIL is released while planning.");
  m.def("evaluate", &evaluate_scenario, py::arg("scenario"), py::arg("params"),
        "The exact report of one curve: params as a dict (x1, x2, x3, x4, h) or a sequence of five; past several "
        "risks or along a road, the chain's genes (each knot's offset, each segment's p1..p4, the exit length).");
}
