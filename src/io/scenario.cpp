#include "riskpath/io/scenario.hpp"

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <system_error>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "riskpath/error.hpp"
#include "riskpath/optimize/iga.hpp"
#include "riskpath/plan/planner.hpp"
#include "riskpath/units.hpp"

namespace riskpath {

namespace {

constexpr std::size_t max_suggestion_distance = 2;

/// Levenshtein distance between a and b.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
    }
  }
  return row[b.size()];
}

/// "; did you mean 'X'?" for the closest of `names` within the suggestion distance, else "".
std::string suggestion(std::string_view given, const std::vector<std::string_view>& names) {
  std::string_view best;
  std::size_t best_distance = max_suggestion_distance + 1;
  for (std::string_view name : names) {
    const std::size_t d = edit_distance(given, name);
    if (d < best_distance) {
      best = name;
      best_distance = d;
    }
  }
  return best.empty() ? std::string() : fmt::format("; did you mean '{}'?", best);
}

std::string join(const std::vector<std::string_view>& names) { return fmt::format("{}", fmt::join(names, ", ")); }

const char* kind(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Scalar: return "a scalar";
    default: return "nothing";
  }
}

/// A scalar the user wrote as a string ('4', "4"), not as a plain YAML value.
bool quoted(const YAML::Node& node) { return node.Tag() == "!"; }

/// Parses all of `text` (a leading '+' allowed) as a T; invalid_argument if anything is left over.
template <typename T>
std::errc parse_all(std::string_view text, T& value) {
  if (text.size() > 1 && text.front() == '+' && text[1] != '-') text.remove_prefix(1);
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr != end ? std::errc::invalid_argument : ec;
}

/// A YAML number: a plain scalar that parses fully as a finite double.
double read_number(const YAML::Node& node, const std::string& field) {
  if (!node.IsScalar()) throw Error(fmt::format("{}: expected a number, got {}", field, kind(node)));
  std::string_view text = node.Scalar();
  if (quoted(node)) throw Error(fmt::format("{}: expected a number, got the string \"{}\"", field, echo(text)));
  double value = 0.0;
  if (parse_all(text, value) != std::errc() || !std::isfinite(value)) {
    throw Error(fmt::format("{}: expected a finite number, got '{}'", field, echo(text)));
  }
  return value;
}

/// A YAML integer literal in the range of T.
template <typename T>
T read_integer(const YAML::Node& node, const std::string& field) {
  const char* what = std::is_signed_v<T> ? "a whole number" : "a non-negative whole number";
  if (!node.IsScalar()) throw Error(fmt::format("{}: expected {}, got {}", field, what, kind(node)));
  std::string_view text = node.Scalar();
  if (quoted(node)) throw Error(fmt::format("{}: expected {}, got the string \"{}\"", field, what, echo(text)));
  T value{};
  const std::errc ec = parse_all(text, value);
  if (ec == std::errc::result_out_of_range) {
    throw Error(fmt::format("{} = {}: must be in [{}, {}]", field, echo(text), std::numeric_limits<T>::min(),
                            std::numeric_limits<T>::max()));
  }
  if (ec != std::errc()) throw Error(fmt::format("{}: expected {}, got '{}'", field, what, echo(text)));
  return value;
}

/// One of an enum's values, by its to_string() name.
template <typename E>
E read_enum(const YAML::Node& node, const std::string& field, std::initializer_list<E> values) {
  std::vector<std::string_view> names;
  for (E e : values) names.emplace_back(to_string(e));
  if (!node.IsScalar()) throw Error(fmt::format("{}: expected one of {}, got {}", field, join(names), kind(node)));
  const std::string& text = node.Scalar();
  for (E e : values) {
    if (text == to_string(e)) return e;
  }
  throw Error(fmt::format("{}: '{}' is not one of {}{}", field, echo(text), join(names),
                          text.size() > 100 ? std::string() : suggestion(text, names)));
}

/// A mapping whose keys are checked against an allowed list, addressed by its key path.
class MapReader {
 public:
  /// Throws unless `node` is a mapping whose keys are distinct and all in `allowed`.
  MapReader(const YAML::Node& node, std::string path, std::vector<std::string_view> allowed)
      : node_(node), path_(std::move(path)) {
    if (!node.IsMap()) {
      throw Error(fmt::format("{}: expected a mapping with keys {}, got {}", path_, join(allowed), kind(node)));
    }
    std::vector<std::string> seen;
    for (const auto& entry : node) {
      if (!entry.first.IsScalar()) throw Error(fmt::format("{}: keys must be plain names", path_));
      const std::string& key = entry.first.Scalar();
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        throw Error(fmt::format("{}: unknown key{} (allowed keys: {})", field(echo(key)),
                                key.size() > 100 ? std::string() : suggestion(key, allowed), join(allowed)));
      }
      if (std::find(seen.begin(), seen.end(), key) != seen.end()) {
        throw Error(fmt::format("{}: duplicate key", field(key)));
      }
      seen.push_back(key);
    }
  }

  /// The key path of `key`, e.g. "vehicle.speed_mps" (top level: "speed_mps").
  std::string field(std::string_view key) const {
    return path_.empty() ? std::string(key) : fmt::format("{}.{}", path_, key);
  }

  bool has(std::string_view key) const { return node_[std::string(key)].IsDefined(); }
  YAML::Node get(std::string_view key) const { return node_[std::string(key)]; }
  YAML::Node required(std::string_view key) const {
    if (!has(key)) throw Error(fmt::format("{}: missing required key", field(key)));
    return get(key);
  }

  double number(std::string_view key) const { return read_number(required(key), field(key)); }
  /// A required number > 0.
  double positive(std::string_view key) const {
    const double value = number(key);
    require_greater(field(key), value, 0.0);
    return value;
  }
  double number_or(std::string_view key, double fallback) const {
    return has(key) ? read_number(get(key), field(key)) : fallback;
  }
  template <typename T>
  void integer_into(std::string_view key, T& target) const {
    if (has(key)) target = read_integer<T>(get(key), field(key));
  }
  void number_into(std::string_view key, double& target) const { target = number_or(key, target); }
  template <typename E>
  E enumeration_or(std::string_view key, E fallback, std::initializer_list<E> values) const {
    return has(key) ? read_enum(get(key), field(key), values) : fallback;
  }

 private:
  YAML::Node node_;
  std::string path_;
};

/// A local point [x, y], m.
Vec2 read_local_point(const YAML::Node& node, const std::string& field) {
  if (!node.IsSequence() || node.size() != 2) throw Error(fmt::format("{}: expected [x, y] (frame local)", field));
  return {read_number(node[0], field + "[0]"), read_number(node[1], field + "[1]")};
}

/// An angle: a number or a DMS string.
double read_angle(const YAML::Node& node, const std::string& field, AngleAxis axis) {
  if (!node.IsScalar())
    throw Error(fmt::format("{}: expected an angle (number or DMS string), got {}", field, kind(node)));
  return parse_angle_deg(node.Scalar(), axis, field);
}

/// A geodetic point {lon_deg, lat_deg}, validated.
GeoPoint read_geo_point(const YAML::Node& node, const std::string& field) {
  if (!node.IsMap()) throw Error(fmt::format("{}: expected {{lon_deg, lat_deg}} (frame geodetic)", field));
  const MapReader map(node, field, {"lon_deg", "lat_deg"});
  const GeoPoint point{read_angle(map.required("lon_deg"), map.field("lon_deg"), AngleAxis::longitude),
                       read_angle(map.required("lat_deg"), map.field("lat_deg"), AngleAxis::latitude)};
  validate(point, field + ".");
  return point;
}

/// The points of a GeoJSON LineString (a bare geometry, a Feature, or the first LineString of a
/// FeatureCollection) in `file`, lon/lat (RFC 7946 §3.1.4).
std::vector<GeoPoint> read_geojson_line(const std::filesystem::path& file, const std::string& field) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  if (ec || !std::filesystem::is_regular_file(file, ec))
    throw Error(fmt::format("{}: {}: cannot read the GeoJSON file", field, file.string()));
  if (size > max_scenario_bytes)
    throw Error(fmt::format("{}: {}: {} bytes, more than the {} MiB riskpath reads", field, file.string(), size, max_scenario_bytes >> 20));
  std::ifstream in(file);
  const nlohmann::json doc = nlohmann::json::parse(in, nullptr, false);
  if (doc.is_discarded()) throw Error(fmt::format("{}: {}: not valid JSON", field, file.string()));
  const auto is = [](const nlohmann::json& g, const char* type) {
    return g.is_object() && g.contains("type") && g["type"].is_string() && g["type"].get<std::string>() == type;
  };
  const auto line_of = [&](const nlohmann::json& g) -> const nlohmann::json* {
    return is(g, "LineString") && g.contains("coordinates") ? &g["coordinates"] : nullptr;
  };
  const nlohmann::json* coordinates = line_of(doc);
  if (!coordinates && is(doc, "Feature") && doc.contains("geometry")) coordinates = line_of(doc["geometry"]);
  if (!coordinates && is(doc, "FeatureCollection") && doc.contains("features") && doc["features"].is_array()) {
    for (const nlohmann::json& f : doc["features"])
      if (f.is_object() && f.contains("geometry") && (coordinates = line_of(f["geometry"]))) break;
  }
  if (!coordinates || !coordinates->is_array())
    throw Error(fmt::format("{}: {}: no LineString (a geometry, a Feature or a FeatureCollection holding one)", field, file.string()));
  std::vector<GeoPoint> points;
  for (std::size_t i = 0; i < coordinates->size(); ++i) {
    const nlohmann::json& c = (*coordinates)[i];
    if (!c.is_array() || c.size() < 2 || !c[0].is_number() || !c[1].is_number())
      throw Error(fmt::format("{}: {}: coordinates[{}] is not [lon, lat]", field, file.string(), i));
    const GeoPoint p{c[0].get<double>(), c[1].get<double>()};
    validate(p, fmt::format("{}[{}].", field, i));
    points.push_back(p);
  }
  return points;
}

/// The most the start may lie off the road it is projected onto, m.
constexpr double max_start_offset_m = 20.0;

void check_start_near(const Road& road, Vec2 start) {
  const double off = std::abs(road.project(start).y);
  if (!(off <= max_start_offset_m))
    throw Error(fmt::format("start: {:.3g} m from global_path; avoidance starts where the start projects onto the road, "
                            "at most {} m off it", off, max_start_offset_m));
}

/// `global_path:` as the road's points in the path frame of `frame`'s choosing: [x, y] points
/// (local), {lon_deg, lat_deg} points or the name of a GeoJSON file (geodetic; relative to the
/// scenario's folder). The path frame's origin is `start` projected onto the road, +X the road's
/// direction there (docs/model.md §13).
void read_global_path(const YAML::Node& node, const YAML::Node& start, Scenario& scenario, const std::filesystem::path& folder) {
  constexpr const char* field = "global_path";
  constexpr std::size_t max_points = 100000;
  if (scenario.frame == Frame::local) {
    if (!node.IsSequence()) throw Error(fmt::format("{}: expected a list of [x, y] points (frame local), got {}", field, kind(node)));
    if (node.size() > max_points) throw Error(fmt::format("{}: {} points given, at most {}", field, node.size(), max_points));
    std::vector<Vec2> user;
    for (std::size_t i = 0; i < node.size(); ++i) user.push_back(read_local_point(node[i], fmt::format("{}[{}]", field, i)));
    const Vec2 from = read_local_point(start, "start");
    const Road probe(user, from, field);
    check_start_near(probe, from);
    const RoadPoint at = probe.at(0.0);
    scenario.plane = PlaneFrame{at.position, at.heading_rad};
    scenario.heading_deg = to_deg(at.heading_rad);
    std::vector<Vec2> path;
    for (Vec2 p : user) path.push_back(scenario.plane.to_path(p));
    scenario.problem.road.emplace(path, Vec2{0.0, 0.0}, field);
    return;
  }
  std::vector<GeoPoint> points;
  if (node.IsScalar()) {
    const std::filesystem::path file = node.Scalar();
    points = read_geojson_line(file.is_absolute() ? file : folder / file, field);
  } else {
    if (!node.IsSequence())
      throw Error(fmt::format("{}: expected a list of {{lon_deg, lat_deg}} points or a GeoJSON file name, got {}", field, kind(node)));
    for (std::size_t i = 0; i < node.size(); ++i) points.push_back(read_geo_point(node[i], fmt::format("{}[{}]", field, i)));
  }
  if (points.size() > max_points) throw Error(fmt::format("{}: {} points given, at most {}", field, points.size(), max_points));
  // A first frame at the start, +X north, finds the projection and the road's direction there.
  const GeoFrame probe(read_geo_point(start, "start"), 0.0);
  std::vector<Vec2> local;
  for (GeoPoint p : points) local.push_back(probe.to_path(p));
  const Road road(local, {0.0, 0.0}, field);
  check_start_near(road, {0.0, 0.0});
  const RoadPoint at = road.at(0.0);
  const double azimuth = std::fmod(360.0 - to_deg(at.heading_rad), 360.0);  // CW from north
  scenario.geo.emplace(probe.from_path(at.position), azimuth < 0.0 ? azimuth + 360.0 : azimuth);
  scenario.heading_deg = scenario.geo->azimuth_deg();
  std::vector<Vec2> path;
  for (GeoPoint p : points) path.push_back(scenario.geo->to_path(p));
  scenario.problem.road.emplace(path, Vec2{0.0, 0.0}, field);
}

/// Reads the frame, the heading (or the road, `global_path`) and the start into the scenario's
/// plane or geodetic frame.
void read_frame(const MapReader& top, Scenario& scenario, const std::filesystem::path& folder) {
  scenario.frame = top.enumeration_or("frame", Frame::local, {Frame::local, Frame::geodetic});
  const YAML::Node start = top.required("start");
  if (top.has("global_path")) {
    if (top.has("heading_deg"))
      throw Error("global_path: give either global_path (a road that bends) or heading_deg (a straight one), not both");
    read_global_path(top.get("global_path"), start, scenario, folder);
    return;
  }
  scenario.heading_deg = top.number_or("heading_deg", 0.0);
  if (scenario.frame == Frame::local) {
    scenario.plane = PlaneFrame{read_local_point(start, "start"), to_rad(scenario.heading_deg)};
  } else {
    scenario.geo.emplace(read_geo_point(start, "start"), scenario.heading_deg);
  }
}

/// A point in the scenario's frame, converted to the path frame.
Vec2 read_path_point(const Scenario& scenario, const YAML::Node& node, const std::string& field) {
  if (scenario.frame == Frame::local) return scenario.plane.to_path(read_local_point(node, field));
  return scenario.geo->to_path(read_geo_point(node, field));
}

/// A named class of risks (`risk_classes:`): the parameters its risks share, each optional.
struct RiskClass {
  std::optional<double> peak, decay, radius_m;
};

/// The most risks and risk classes a scenario may give: each risk is a knot of the planned chain
/// and a term of every field evaluation (a bound on the work, issue #7).
constexpr std::size_t max_risks = 100;

std::map<std::string, RiskClass, std::less<>> read_risk_classes(const YAML::Node& node) {
  if (!node.IsMap()) throw Error(fmt::format("risk_classes: expected a mapping of class names, got {}", kind(node)));
  if (node.size() > max_risks) throw Error(fmt::format("risk_classes: {} given, at most {}", node.size(), max_risks));
  std::map<std::string, RiskClass, std::less<>> classes;
  for (const auto& entry : node) {
    if (!entry.first.IsScalar()) throw Error("risk_classes: class names must be plain names");
    const std::string name = entry.first.Scalar();
    const MapReader map(entry.second, fmt::format("risk_classes.{}", echo(name)), {"peak", "decay", "radius_m"});
    RiskClass c;
    for (const auto& [key, value] : {std::pair{"peak", &c.peak}, {"decay", &c.decay}, {"radius_m", &c.radius_m}})
      if (map.has(key)) *value = map.positive(key);
    if (!classes.emplace(name, c).second) throw Error(fmt::format("risk_classes.{}: duplicate class", echo(name)));
  }
  return classes;
}

/// One risk point; `class: NAME` takes the class's peak, decay and radius_m where the entry gives
/// none of its own.
RiskPoint read_risk(const YAML::Node& node, const std::string& at, const Scenario& scenario,
                    const std::map<std::string, RiskClass, std::less<>>& classes) {
  const MapReader map(node, at, {"position", "peak", "decay", "radius_m", "class"});
  RiskClass c;
  if (map.has("class")) {
    const YAML::Node name = map.get("class");
    if (!name.IsScalar()) throw Error(fmt::format("{}: expected a class name, got {}", map.field("class"), kind(name)));
    const auto found = classes.find(name.Scalar());
    if (found == classes.end()) {
      std::string known;
      for (const auto& [k, v] : classes) known += (known.empty() ? "" : ", ") + k;
      throw Error(fmt::format("{}: unknown class \"{}\" (risk_classes: {})", map.field("class"), echo(name.Scalar()),
                              known.empty() ? "none given" : known));
    }
    c = found->second;
  }
  const auto value = [&](std::string_view key, const std::optional<double>& from_class) -> std::optional<double> {
    if (map.has(key)) return map.positive(key);
    return from_class;
  };
  RiskPoint risk;
  risk.position = read_path_point(scenario, map.required("position"), map.field("position"));
  const std::optional<double> peak = value("peak", c.peak), decay = value("decay", c.decay);
  if (!peak) throw Error(fmt::format("{}: missing required key (or a class that gives it)", map.field("peak")));
  if (!decay) throw Error(fmt::format("{}: missing required key (or a class that gives it)", map.field("decay")));
  risk.peak = *peak, risk.decay = *decay, risk.radius_m = value("radius_m", c.radius_m);
  return risk;
}

std::vector<RiskPoint> read_risks(const YAML::Node& node, const Scenario& scenario,
                                  const std::map<std::string, RiskClass, std::less<>>& classes) {
  if (!node.IsSequence()) throw Error(fmt::format("risks: expected a list of risk points, got {}", kind(node)));
  if (node.size() == 0) throw Error("risks: no risk point given; at least one is needed");
  if (node.size() > max_risks) throw Error(fmt::format("risks: {} risk points given, at most {}", node.size(), max_risks));
  std::vector<RiskPoint> risks;
  for (std::size_t i = 0; i < node.size(); ++i) risks.push_back(read_risk(node[i], fmt::format("risks[{}]", i), scenario, classes));
  return risks;
}

Corridor read_corridor(const YAML::Node& node) {
  const MapReader map(node, "corridor", {"left_m", "right_m"});
  const Corridor corridor{map.number("left_m"), map.number("right_m")};
  require_at_least(map.field("left_m"), corridor.left_m, 0.0);
  require_at_least(map.field("right_m"), corridor.right_m, 0.0);
  if (corridor.left_m == 0.0 && corridor.right_m == 0.0) {
    throw Error("corridor: left_m and right_m are both 0; at least one side must be > 0");
  }
  return corridor;
}

/// The vehicle's state at the start relative to the global path (docs/model.md §2.5); every key
/// optional, default 0.
StartState read_start_state(const YAML::Node& node) {
  const MapReader map(node, "start_state", {"offset_m", "heading_deg", "curvature"});
  StartState s;
  map.number_into("offset_m", s.offset_m);
  const double heading_deg = map.number_or("heading_deg", 0.0);
  if (!(heading_deg > -90.0 && heading_deg < 90.0))
    throw_field_error(map.field("heading_deg"), heading_deg, "must be in (-90, 90)");
  s.heading_rad = to_rad(heading_deg);
  map.number_into("curvature", s.curvature);
  return s;
}

/// An angle in degrees in (0, 90), returned in radians.
double read_limit_angle(const MapReader& map, std::string_view key, double fallback_rad) {
  if (!map.has(key)) return fallback_rad;
  const double deg = map.number(key);
  require_open_interval(map.field(key), deg, 0.0, 90.0);
  return to_rad(deg);
}

Vehicle read_vehicle(const YAML::Node& node) {
  const MapReader map(node, "vehicle",
                      {"wheelbase_m", "max_lateral_accel_g", "max_lateral_accel_mps2", "speed_mps", "radius_m",
                       "max_heading_deg", "curvature_model", "max_curvature", "max_steer_deg", "gravity_mps2",
                       "max_steer_rate_deg_s"});
  Vehicle vehicle;
  vehicle.wheelbase_m = map.positive("wheelbase_m");

  const bool in_g = map.has("max_lateral_accel_g");
  if (in_g && map.has("max_lateral_accel_mps2")) {
    throw Error("vehicle: max_lateral_accel_g and max_lateral_accel_mps2 both given; give exactly one");
  }
  if (!in_g && !map.has("max_lateral_accel_mps2")) {
    throw Error("vehicle.max_lateral_accel_mps2: missing required key (or give max_lateral_accel_g)");
  }
  const double gravity = map.number_or("gravity_mps2", standard_gravity_mps2);
  require_greater(map.field("gravity_mps2"), gravity, 0.0);
  const std::string accel_key = in_g ? "max_lateral_accel_g" : "max_lateral_accel_mps2";
  const double accel = map.positive(accel_key);
  vehicle.max_lateral_accel_mps2 = in_g ? accel * gravity : accel;

  vehicle.speed_mps = map.positive("speed_mps");
  vehicle.radius_m = map.positive("radius_m");
  vehicle.max_heading_rad = read_limit_angle(map, "max_heading_deg", vehicle.max_heading_rad);
  vehicle.max_steer_rad = read_limit_angle(map, "max_steer_deg", vehicle.max_steer_rad);
  vehicle.curvature_model = map.enumeration_or("curvature_model", vehicle.curvature_model,
                                               {CurvatureModel::lateral_accel, CurvatureModel::paper});
  if (map.has("max_curvature")) vehicle.max_curvature = map.positive("max_curvature");
  if (map.has("max_steer_rate_deg_s")) vehicle.max_steer_rate_rad_s = to_rad(map.positive("max_steer_rate_deg_s"));
  return vehicle;
}

OptimizerSettings read_optimizer(const YAML::Node& node) {
  // Keys of one algorithm only; the other's are refused, since they would change nothing.
  static constexpr std::string_view iga_keys[] = {
      "population",       "generations",       "elite_fraction",       "roulette_fraction", "mutation_rate",
      "local_radius_m",   "stall_generations", "improvement_share",    "dominant_probability", "stop_after_stall"};
  static constexpr std::string_view fast_keys[] = {"samples",           "starts",            "local_evaluations",
                                                   "local_step_share",  "polish_evaluations", "escalation_evaluations"};
  std::vector<std::string_view> keys = {"algorithm", "seed", "time_budget_ms", "threads"};
  keys.insert(keys.end(), std::begin(iga_keys), std::end(iga_keys));
  keys.insert(keys.end(), std::begin(fast_keys), std::end(fast_keys));
  const MapReader map(node, "optimizer", keys);
  OptimizerSettings settings;
  settings.algorithm = map.enumeration_or("algorithm", settings.algorithm, {Algorithm::fast, Algorithm::iga});
  const bool fast = settings.algorithm == Algorithm::fast;
  IgaParams& iga = settings.iga;
  map.integer_into("population", iga.population);
  map.integer_into("generations", iga.generations);
  map.number_into("elite_fraction", iga.elite_fraction);
  map.number_into("roulette_fraction", iga.roulette_fraction);
  map.number_into("mutation_rate", iga.mutation_rate);
  map.number_into("local_radius_m", iga.local_radius_m);
  map.integer_into("stall_generations", iga.stall_generations);
  map.number_into("improvement_share", iga.improvement_share);
  map.number_into("dominant_probability", iga.dominant_probability);
  map.integer_into("stop_after_stall", iga.stop_after_stall);
  map.integer_into("seed", iga.seed);
  FastParams& f = settings.fast;
  map.integer_into("samples", f.samples);
  map.integer_into("starts", f.starts);
  map.integer_into("local_evaluations", f.local.first_evaluations);
  map.number_into("local_step_share", f.local_step_share);
  map.integer_into("polish_evaluations", f.local.polish_evaluations);
  map.integer_into("escalation_evaluations", f.escalation_evaluations);
  map.number_into("time_budget_ms", settings.time_budget_ms);
  map.integer_into("threads", settings.threads);
  for (std::string_view key : fast ? std::span<const std::string_view>(iga_keys) : std::span<const std::string_view>(fast_keys)) {
    if (map.has(key)) {
      throw Error(fmt::format("optimizer.{}: applies to algorithm {} only (this scenario plans with {})", key,
                              fast ? "iga" : "fast", fast ? "fast" : "iga"));
    }
  }
  return settings;
}

Sensor read_sensor(const YAML::Node& node) {
  const MapReader map(node, "sensor", {"range_m", "noise_m", "seed"});
  Sensor sensor;
  if (map.has("range_m")) sensor.range_m = map.positive("range_m");
  map.number_into("noise_m", sensor.noise_m);
  require_at_least(map.field("noise_m"), sensor.noise_m, 0.0);
  map.integer_into("seed", sensor.seed);
  return sensor;
}

std::vector<RiskUpdate> read_risk_updates(const YAML::Node& node, const Scenario& scenario) {
  if (!node.IsSequence()) throw Error(fmt::format("risk_updates: expected a list of {{t_s, position}}, got {}", kind(node)));
  if (node.size() > max_risk_updates)
    throw Error(fmt::format("risk_updates: {} given, at most {} (each may replan)", node.size(), max_risk_updates));
  std::vector<RiskUpdate> updates;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const MapReader map(node[i], fmt::format("risk_updates[{}]", i), {"t_s", "position", "risk"});
    RiskUpdate update;
    update.t_s = map.number("t_s");
    if (map.has("risk")) {
      map.integer_into("risk", update.risk);
      if (update.risk >= scenario.problem.risks.size())
        throw_field_error(map.field("risk"), static_cast<double>(update.risk),
                          fmt::format("must name one of the {} risks (0 to {})", scenario.problem.risks.size(), scenario.problem.risks.size() - 1));
    }
    require_at_least(map.field("t_s"), update.t_s, 0.0);
    if (!updates.empty() && update.t_s < updates.back().t_s) {
      throw_field_error(map.field("t_s"), update.t_s, fmt::format("must be >= the previous update's {}", updates.back().t_s));
    }
    update.position = read_path_point(scenario, map.required("position"), map.field("position"));
    updates.push_back(update);
  }
  return updates;
}

SimulationSettings read_simulation(const YAML::Node& node) {
  const MapReader map(node, "simulation",
                      {"dt_s", "duration_s", "start_before_m", "tracker", "lookahead_m", "max_steer_rate_deg_s",
                       "planning_latency_s", "clearance_margin_m", "replan_offset_m", "replan_heading_deg",
                       "rejoin_tolerance_m", "rejoin_heading_deg", "brake_decel_mps2", "run_out_m"});
  SimulationSettings s;
  map.number_into("dt_s", s.dt_s);
  map.number_into("duration_s", s.duration_s);
  map.number_into("start_before_m", s.start_before_m);
  s.tracker = map.enumeration_or("tracker", s.tracker, {TrackerKind::pure_pursuit});
  map.number_into("lookahead_m", s.pure_pursuit.lookahead_m);
  if (map.has("max_steer_rate_deg_s")) s.max_steer_rate_rad_s = to_rad(map.positive("max_steer_rate_deg_s"));
  map.number_into("planning_latency_s", s.planning_latency_s);
  map.number_into("clearance_margin_m", s.clearance_margin_m);
  map.number_into("replan_offset_m", s.replan_offset_m);
  if (map.has("replan_heading_deg")) {
    const double deg = map.number("replan_heading_deg");
    if (!(deg >= 0.0 && deg < 90.0)) throw_field_error(map.field("replan_heading_deg"), deg, "must be in [0, 90)");
    s.replan_heading_rad = to_rad(deg);
  }
  map.number_into("rejoin_tolerance_m", s.rejoin_tolerance_m);
  s.rejoin_heading_rad = read_limit_angle(map, "rejoin_heading_deg", s.rejoin_heading_rad);
  map.number_into("brake_decel_mps2", s.brake_decel_mps2);
  map.number_into("run_out_m", s.run_out_m);
  validate(s);  // names the other keys as written (the degree keys are checked above)
  return s;
}

/// How far reject_tags walks: a scenario nests a few levels and holds a few hundred nodes, while
/// aliases can make a document cyclic (`&a [*a]`: fuzz_scenario overflowed the stack) or
/// exponentially large (a "billion laughs").
constexpr int max_yaml_depth = 64;
constexpr long max_yaml_nodes = 100000;

/// Throws Error naming the key path of the first node that carries a YAML tag (`!!str 4.0`,
/// `!!python/object/apply:...`): tags would change what a value means, and riskpath reads none.
/// Also throws where the document nests deeper than max_yaml_depth or, aliases expanded, holds
/// more than max_yaml_nodes nodes.
void reject_tags(const YAML::Node& node, const std::string& path, int depth, long& nodes) {
  if (depth > max_yaml_depth || ++nodes > max_yaml_nodes) {
    throw Error(fmt::format("{}: the document nests deeper than {} levels or holds more than {} nodes (aliases "
                            "expanded)", path.empty() ? "the top level" : path, max_yaml_depth, max_yaml_nodes));
  }
  const std::string& tag = node.Tag();
  if (!tag.empty() && tag != "?" && tag != "!") {
    throw Error(fmt::format("{}: YAML tags are not read (found '{}'); write the plain value",
                            path.empty() ? "the top level" : path, echo(tag)));
  }
  if (node.IsMap()) {
    for (const auto& entry : node) {
      const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : std::string("?");
      const std::string field = path.empty() ? echo(key) : fmt::format("{}.{}", path, echo(key));
      reject_tags(entry.first, field, depth + 1, nodes);
      reject_tags(entry.second, field, depth + 1, nodes);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) reject_tags(node[i], fmt::format("{}[{}]", path, i), depth + 1, nodes);
  }
}

/// Counts the documents a parse meets, and where the second one starts.
class DocumentCounter : public YAML::EventHandler {
 public:
  int documents = 0;
  YAML::Mark second;
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents == 2) second = mark;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

/// The one YAML document of `text`: a second one (after `---`, or anything after a JSON object)
/// is an error, and so is any tag. The second document is looked for by two steps of yaml-cpp's
/// parser, not by YAML::LoadAll, which loops for ever on some inputs (fuzz_scenario found one).
YAML::Node load_yaml(std::string_view text) {
  const std::string source(text);
  YAML::Node root;
  DocumentCounter counter;
  try {
    root = YAML::Load(source);
    std::istringstream in(source);
    YAML::Parser parser(in);
    if (parser.HandleNextDocument(counter)) parser.HandleNextDocument(counter);
  } catch (const YAML::Exception& e) {
    throw Error(fmt::format("YAML syntax error at line {}, column {}: {}", e.mark.line + 1, e.mark.column + 1, e.msg));
  }
  if (counter.documents > 1) {
    throw Error(fmt::format("more than one document: text after the scenario{} (a scenario is one YAML document or one "
                            "JSON object)",
                            counter.second.is_null() ? std::string() : fmt::format(" at line {}", counter.second.line + 1)));
  }
  if (!root.IsDefined() || root.IsNull()) return YAML::Node();
  long nodes = 0;
  reject_tags(root, "", 0, nodes);
  return root;
}

Scenario read_scenario(std::string_view text, const std::filesystem::path& folder) {
  const YAML::Node root = load_yaml(text);
  if (root.IsNull()) throw Error("scenario is empty");
  static const std::vector<std::string_view> top_keys{
      "frame",     "start",     "heading_deg", "risks",        "risk_distance",
      "corridor",  "vehicle",   "optimizer",   "sensor",       "risk_updates", "simulation",
      "start_state", "risk_classes", "global_path"};
  if (!root.IsMap()) {
    throw Error(fmt::format("the top level must be a mapping with keys {}, got {}", join(top_keys), kind(root)));
  }
  const MapReader top(root, "", top_keys);

  Scenario scenario;
  read_frame(top, scenario, folder);
  PlanningProblem& problem = scenario.problem;
  const auto classes = top.has("risk_classes") ? read_risk_classes(top.get("risk_classes"))
                                                : std::map<std::string, RiskClass, std::less<>>{};
  problem.risks = read_risks(top.required("risks"), scenario, classes);
  problem.risk_distance =
      top.enumeration_or("risk_distance", problem.risk_distance, {RiskDistance::edge, RiskDistance::center});
  if (top.has("corridor")) problem.corridor = read_corridor(top.get("corridor"));
  if (top.has("start_state")) problem.start_state = read_start_state(top.get("start_state"));
  problem.vehicle = read_vehicle(top.required("vehicle"));
  if (top.has("optimizer")) scenario.optimizer = read_optimizer(top.get("optimizer"));
  if (top.has("sensor")) scenario.sensor = read_sensor(top.get("sensor"));
  if (top.has("risk_updates")) scenario.risk_updates = read_risk_updates(top.get("risk_updates"), scenario);
  if (top.has("simulation")) scenario.simulation = read_simulation(top.get("simulation"));

  validate(scenario.optimizer);
  validate(problem);
  return scenario;
}

/// The message on one line: control characters (from quoted keys or values) become spaces.
std::string one_line(std::string message) {
  for (char& c : message) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  }
  return message;
}

}  // namespace

Scenario parse_scenario(std::string_view text, std::string_view source) {
  try {
    Scenario scenario = read_scenario(text, std::filesystem::path(source).parent_path());
    scenario.source = source;
    return scenario;
  } catch (const Error& e) {
    throw Error(one_line(fmt::format("{}: {}", source, e.what())));
  }
}

Scenario load_scenario(const std::filesystem::path& file) {
  const auto fail = [&](std::string_view reason) {
    throw Error(one_line(fmt::format("{}: cannot read file: {}", file.string(), reason)));
  };
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) fail("is a directory");
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(std::strerror(errno));
  std::string text(max_scenario_bytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) fail("read error");
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > max_scenario_bytes) {
    fail(fmt::format("larger than {} MiB, the most riskpath reads", max_scenario_bytes >> 20));
  }
  return parse_scenario(text, file.string());
}

SimulationSetup simulation_setup(const Scenario& scenario) {
  return {scenario.problem, scenario.optimizer, scenario.sensor, scenario.risk_updates, scenario.simulation};
}

const char* to_string(Frame frame) {
  switch (frame) {
    case Frame::local: return "local";
    case Frame::geodetic: return "geodetic";
  }
  return "unknown";
}

}  // namespace riskpath
