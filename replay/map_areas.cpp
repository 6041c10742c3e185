#include "replay/map_areas.h"

#include <fmt/format.h>

#include <unordered_map>

// The project's GML reader lives in agent/ today (issue 11 moves it to rcrs_map/); only this file names it.
#include "rcrs_map/gml_map.h"
#include "rcrs_map/map_error.h"
#include "rcrs_protocol/urn.h"
#include "replay/truth_tracker.h"

namespace rcrs::replay {

std::filesystem::path find_map_gml(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  if (fs::is_regular_file(path)) return path;
  for (const fs::path& p : {path / "map.gml", path / "map" / "map.gml"})
    if (fs::is_regular_file(p)) return p;
  throw ReplayError(path.string() + ": no map.gml there (nor in map/)");
}

std::vector<Area> load_map_areas(const std::filesystem::path& path) {
  const std::filesystem::path gml = find_map_gml(path);
  try {
    map::GmlMap map = map::load_gml_map(gml);
    return areas_of(map.entities);
  } catch (const map::MapError& e) {
    throw ReplayError(e.what());  // names the file and the element already
  } catch (const std::exception& e) {
    throw ReplayError(fmt::format("{}: {}", gml.string(), e.what()));
  }
}

void check_map_matches(const std::vector<Area>& map, const std::string& map_name, const Game& game) {
  std::unordered_map<EntityId, std::int32_t> in_map;
  for (const Area& a : map) in_map[a.id] = a.urn;
  for (const Area& a : game.areas) {
    auto it = in_map.find(a.id);
    if (it == in_map.end())
      throw ReplayError(fmt::format("{} and {} are not the same map: area {} of the game is not in the map",
                                    map_name, game.source, a.id));
    if (urn::is_building_type(it->second) != urn::is_building_type(a.urn))
      throw ReplayError(fmt::format("{} and {} are not the same map: area {} is a {} in one and a {} in the other",
                                    map_name, game.source, a.id, urn::entity_name(it->second),
                                    urn::entity_name(a.urn)));
  }
  if (in_map.size() != game.areas.size())
    throw ReplayError(fmt::format("{} and {} are not the same map: {} areas against {}", map_name, game.source,
                                  in_map.size(), game.areas.size()));
}

}  // namespace rcrs::replay
