#pragma once
// Helpers shared by the result-I/O and CLI tests: temporary directories, file text, and the
// structural checks of riskpath's GeoJSON (RFC 7946).

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace riskpath::testing {

/// A fresh, empty directory under the system's temporary directory, unique to this process and `name`.
inline std::filesystem::path fresh_temp_dir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("riskpath-test-" + std::to_string(::getpid()) + "-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// The whole text of a file ("" if it cannot be read).
inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// A position is [lon, lat] with lon in [-180, 180] and lat in [-90, 90].
inline void expect_position(const nlohmann::json& position) {
  ASSERT_TRUE(position.is_array());
  ASSERT_EQ(position.size(), 2u);
  ASSERT_TRUE(position[0].is_number() && position[1].is_number());
  EXPECT_LE(std::abs(position[0].get<double>()), 180.0);
  EXPECT_LE(std::abs(position[1].get<double>()), 90.0);
}

/// A FeatureCollection with no "crs" member: the avoidance path and the global path as LineStrings
/// of at least two positions (MultiLineStrings, cut where they cross the antimeridian), and one
/// Point per risk.
inline void expect_valid_geojson(const nlohmann::json& geojson) {
  ASSERT_TRUE(geojson.is_object());
  EXPECT_EQ(geojson.at("type"), "FeatureCollection");
  EXPECT_FALSE(geojson.contains("crs"));
  const nlohmann::json& features = geojson.at("features");
  ASSERT_TRUE(features.is_array());
  int paths = 0;
  int risks = 0;
  for (const nlohmann::json& feature : features) {
    EXPECT_EQ(feature.at("type"), "Feature");
    EXPECT_FALSE(feature.contains("crs"));
    const nlohmann::json& geometry = feature.at("geometry");
    const std::string type = geometry.at("type");
    const std::string name = feature.at("properties").at("name");
    if (type == "LineString") {
      ASSERT_GE(geometry.at("coordinates").size(), 2u);
      for (const nlohmann::json& position : geometry.at("coordinates")) expect_position(position);
      paths += name == "avoidance_path" || name == "global_path";
    } else if (type == "MultiLineString") {  // a line cut at the antimeridian (RFC 7946 §3.1.9)
      ASSERT_GE(geometry.at("coordinates").size(), 2u);
      for (const nlohmann::json& part : geometry.at("coordinates")) {
        ASSERT_GE(part.size(), 2u);
        for (const nlohmann::json& position : part) expect_position(position);
        for (std::size_t i = 1; i < part.size(); ++i)
          EXPECT_LE(std::abs(part[i][0].get<double>() - part[i - 1][0].get<double>()), 180.0);
      }
      paths += name == "avoidance_path" || name == "global_path";
    } else {
      EXPECT_EQ(type, "Point");
      EXPECT_EQ(name, "risk");
      expect_position(geometry.at("coordinates"));
      for (const char* key : {"peak", "decay", "radius_m"}) EXPECT_TRUE(feature["properties"][key].is_number()) << key;
      ++risks;
    }
  }
  EXPECT_EQ(paths, 2);
  EXPECT_EQ(risks, 1);
}

}  // namespace riskpath::testing
