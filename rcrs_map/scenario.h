#pragma once
/// @file RCRS scenario files (scenario.xml) and applying them to an imported map as the kernel's GIS does.
///
/// Applying (GisScenario.apply): refuges, gas stations, fire stations, police offices and ambulance centres
/// replace their building with the same properties and the new type (refuges add BED_CAPACITY,
/// REFILL_CAPACITY, OCCUPIED_BEDS 0, WAITING_LIST_SIZE 0, CAPACITY 0; gas stations get IMPORTANCE 5);
/// hydrants turn roads into Hydrant; humans are placed at their area's centroid with POSITION, STAMINA/HP
/// 10000, DAMAGE/BURIEDNESS/DIRECTION/TRAVEL_DISTANCE 0, an empty POSITION_HISTORY and, for brigades, a full
/// tank. Fires set IGNITION only with `include_hidden` (KAConnectOK never carries it). Human ids: the kernel
/// draws them at random (`scenario.human.random-id`); here they are consecutive from `first_human_id`.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "rcrs_map/gml_map.h"
#include "rcrs_protocol/entity.h"

namespace rcrs::map {

/// A refuge entry of a scenario.
struct RefugeSpec {
  EntityId location = 0;       ///< The building.
  int bed_capacity = 1000;     ///< scenario:bedCapacity (default gis.map.refuge.default-bedCapacity).
  int refill_capacity = 1000;  ///< scenario:refillCapacity (default gis.map.refuge.default-refillCapacity).
  bool operator==(const RefugeSpec&) const = default;
};

/// The content of a scenario.xml, every list in file order (locations are area ids).
struct Scenario {
  std::vector<EntityId> fires;              ///< scenario:fire (buildings ignited at step 1).
  std::vector<RefugeSpec> refuges;          ///< scenario:refuge.
  std::vector<EntityId> hydrants;           ///< scenario:hydrant (roads).
  std::vector<EntityId> gas_stations;       ///< scenario:gasstation (buildings).
  std::vector<EntityId> fire_stations;      ///< scenario:firestation (buildings).
  std::vector<EntityId> police_offices;     ///< scenario:policeoffice (buildings).
  std::vector<EntityId> ambulance_centres;  ///< scenario:ambulancecentre (buildings).
  std::vector<EntityId> fire_brigades;      ///< scenario:firebrigade (any area).
  std::vector<EntityId> police_forces;      ///< scenario:policeforce (any area).
  std::vector<EntityId> ambulance_teams;    ///< scenario:ambulanceteam (any area).
  std::vector<EntityId> civilians;          ///< scenario:civilian (any area).
  bool operator==(const Scenario&) const = default;
};

/// Reads a scenario file; throws MapError naming the file and element.
Scenario load_scenario(const std::filesystem::path& file);
/// Parses scenario XML; `source_name` is used in error messages. Throws MapError.
Scenario parse_scenario(std::string_view xml, const std::string& source_name);
/// Writes a scenario as RCRS scenario XML (the dialect parse_scenario and the kernel read).
std::string write_scenario(const Scenario& scenario);

/// Settings of applying a scenario that the kernel takes from its config.
struct ScenarioOptions {
  int tank_maximum = 15000;     ///< fire.tank.maximum: the brigades' initial WATER_QUANTITY.
  EntityId first_human_id = 0;  ///< Id of the first human created; 0 = largest area id + 1.
  bool include_hidden =
      false;  ///< Also set IGNITION (true on fires, false elsewhere), hidden in KAConnectOK.
};

/// The ids of what applying a scenario created (in file order).
struct ScenarioPlacement {
  std::vector<EntityId> fire_brigades;    ///< Fire brigade ids.
  std::vector<EntityId> police_forces;    ///< Police force ids.
  std::vector<EntityId> ambulance_teams;  ///< Ambulance team ids.
  std::vector<EntityId> civilians;        ///< Civilian ids.
};

/// Applies a scenario to an entity table of areas; throws MapError (naming `source_name` and the scenario
/// element kind and location) when a location does not exist or has the wrong type.
ScenarioPlacement apply_scenario(const Scenario& scenario, EntityTable& entities,
                                 const ScenarioOptions& options = {},
                                 const std::string& source_name = "scenario");

/// A map folder as the kernel loads it: map.gml plus scenario.xml (when present), applied.
struct LoadedMap {
  GmlMap map;                   ///< The imported map; `map.entities` has the scenario applied.
  Scenario scenario;            ///< The scenario read (empty when there was none).
  ScenarioPlacement placement;  ///< What applying it created.
  bool has_scenario = false;    ///< True when scenario.xml was present.
};

/// Loads `dir/map.gml` and, if present, `dir/scenario.xml` (or `dir/map/…` when `dir` holds a map/ folder).
LoadedMap load_map_directory(const std::filesystem::path& dir, const GmlImportOptions& gml = {},
                             const ScenarioOptions& scenario = {});

}  // namespace rcrs::map
