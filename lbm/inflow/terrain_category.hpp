#pragma once
// The terrain categories of EN 1991-1-4 (Table 4.1; DIN EN 1991-1-4 uses the
// same z0 and z_min): the roughness length z0 and the minimum height z_min
// of the logarithmic wind profile, by category name.
#include <array>
#include <optional>
#include <string_view>

namespace velarium::lbm {

struct TerrainCategory {
  std::string_view name;         // "0", "I", "II", "III", "IV"
  double roughnessLength;        // z0, m
  double minimumHeight;          // z_min, m
  std::string_view description;  // the standard's wording, shortened
};

inline constexpr std::array<TerrainCategory, 5> kTerrainCategories{{
    {"0", 0.003, 1, "sea or coastal area exposed to the open sea"},
    {"I", 0.01, 1, "lakes or flat horizontal area with negligible vegetation and without obstacles"},
    {"II", 0.05, 2, "low vegetation such as grass and isolated obstacles (trees, buildings) at least 20 heights apart"},
    {"III", 0.3, 5, "regular cover of vegetation or buildings or isolated obstacles at most 20 heights apart (villages, "
                    "suburbs, permanent forest)"},
    {"IV", 1.0, 10, "at least 15 % of the surface covered with buildings of average height above 15 m"},
}};

inline std::optional<TerrainCategory> terrainCategory(std::string_view name) {
  for (const auto& t : kTerrainCategories)
    if (t.name == name) return t;
  return std::nullopt;
}

}  // namespace velarium::lbm
