#include "rcrs_map/scenario.h"

#include <algorithm>
#include <iterator>
#include <sstream>
#include <string_view>
#include <utility>

#include "rcrs_map/map_error.h"
#include "rcrs_map/xml_support.h"
#include "rcrs_protocol/urn.h"

namespace rcrs::map {

namespace {

using detail::is;
using detail::XmlDocument;

/// Replaces an entity by one of another type with the same properties.
void retype(EntityTable& entities, const Entity& old, std::int32_t new_urn) {
  Entity replacement(old.id(), new_urn);
  for (const Property& p : old.properties()) replacement.set(p.urn, p.value);
  entities.insert(std::move(replacement));
}

/// The scenario elements that are just a location, with the list each goes into, in the order
/// write_scenario writes them.
constexpr std::pair<std::string_view, std::vector<EntityId> Scenario::*> kLocationLists[] = {
    {"fire", &Scenario::fires},
    {"hydrant", &Scenario::hydrants},
    {"gasstation", &Scenario::gas_stations},
    {"firestation", &Scenario::fire_stations},
    {"policeoffice", &Scenario::police_offices},
    {"ambulancecentre", &Scenario::ambulance_centres},
    {"civilian", &Scenario::civilians},
    {"firebrigade", &Scenario::fire_brigades},
    {"policeforce", &Scenario::police_forces},
    {"ambulanceteam", &Scenario::ambulance_teams},
};

}  // namespace

Scenario load_scenario(const std::filesystem::path& file) {
  return parse_scenario(read_text_file(file), file.string());
}

Scenario parse_scenario(std::string_view xml, const std::string& source_name) {
  const XmlDocument doc{std::string(xml), source_name};
  const pugi::xml_node root = doc.root();
  if (!is(root, "scenario")) throw doc.error(root, "the root element must be scenario:scenario");
  Scenario s;
  for (pugi::xml_node e = root.first_child(); e; e = e.next_sibling()) {
    if (e.type() != pugi::node_element) continue;
    const std::string_view kind = detail::local_name(e.name());
    auto location = [&] {
      const int id = doc.int_attribute(e, "location", 0, /*required=*/true);
      if (id <= 0) throw doc.error(e, "scenario:location must be a positive area id");
      return id;
    };
    if (kind == "refuge") {
      RefugeSpec r;
      r.location = location();
      r.bed_capacity = doc.int_attribute(e, "bedCapacity", r.bed_capacity, false);
      r.refill_capacity = doc.int_attribute(e, "refillCapacity", r.refill_capacity, false);
      s.refuges.push_back(r);
    } else if (const auto* it = std::find_if(std::begin(kLocationLists), std::end(kLocationLists),
                                             [&](const auto& l) { return l.first == kind; });
               it != std::end(kLocationLists)) {
      (s.*(it->second)).push_back(location());
    }
    // Other elements (scenario:aftershock, …) carry nothing the entity table holds; they are ignored.
  }
  return s;
}

std::string write_scenario(const Scenario& s) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\n"
      << "<scenario:scenario xmlns:scenario=\"urn:roborescue:map:scenario\">\n";
  for (const RefugeSpec& r : s.refuges) {
    out << "  <scenario:refuge scenario:location=\"" << r.location << "\" scenario:bedCapacity=\""
        << r.bed_capacity << "\" scenario:refillCapacity=\"" << r.refill_capacity << "\" />\n";
  }
  for (const auto& [tag, ids] : kLocationLists) {
    for (EntityId id : s.*ids) out << "  <scenario:" << tag << " scenario:location=\"" << id << "\" />\n";
  }
  out << "</scenario:scenario>\n";
  return out.str();
}

ScenarioPlacement apply_scenario(const Scenario& s, EntityTable& entities, const ScenarioOptions& options,
                                 const std::string& source_name) {
  namespace ent = urn::entity;
  namespace prop = urn::prop;
  auto fail = [&](const char* kind, EntityId location, const std::string& problem) {
    return MapError(
        source_name,
        std::string("scenario:") + kind + " scenario:location=\"" + std::to_string(location) + "\"", 0,
        problem);
  };
  auto building = [&](const char* kind, EntityId id) -> const Entity& {
    const Entity* e = entities.find(id);
    if (e == nullptr) throw fail(kind, id, "no such building in the map");
    if (!urn::is_building_type(e->urn()))
      throw fail(kind, id, "area " + std::to_string(id) + " is not a building");
    return *e;
  };

  for (const RefugeSpec& r : s.refuges) {
    Entity refuge = building("refuge", r.location);
    Entity replacement(refuge.id(), ent::kRefuge);
    for (const Property& p : refuge.properties()) replacement.set(p.urn, p.value);
    replacement.set(prop::kBedCapacity, r.bed_capacity);
    replacement.set(prop::kRefillCapacity, r.refill_capacity);
    replacement.set(prop::kOccupiedBeds, 0);
    replacement.set(prop::kCapacity, 0);
    replacement.set(prop::kWaitingListSize, 0);
    entities.insert(std::move(replacement));
  }
  for (EntityId id : s.gas_stations) {
    const Entity b = building("gasstation", id);
    retype(entities, b, ent::kGasStation);
    entities.find_mutable(id)->set(prop::kImportance, 5);
  }
  for (EntityId id : s.hydrants) {
    const Entity* e = entities.find(id);
    if (e == nullptr || e->urn() != ent::kRoad) throw fail("hydrant", id, "no such road in the map");
    retype(entities, Entity(*e), ent::kHydrant);
  }
  for (EntityId id : s.fires) {
    const Entity& b = building("fire", id);
    (void)b;
  }
  if (options.include_hidden) {
    for (auto& [id, e] : entities.entities()) {
      if (urn::is_building_type(e.urn())) entities.find_mutable(id)->set(prop::kIgnition, false);
    }
    for (EntityId id : s.fires) entities.find_mutable(id)->set(prop::kIgnition, true);
  }

  EntityId next_id = options.first_human_id;
  if (next_id <= 0) {
    next_id = 0;
    for (const auto& [id, e] : entities.entities()) next_id = std::max(next_id, id);
    ++next_id;
  }
  ScenarioPlacement placement;
  auto place = [&](const char* kind, std::int32_t type, EntityId location, std::vector<EntityId>& ids) {
    const Entity* area = entities.find(location);
    if (area == nullptr) throw fail(kind, location, "no such area in the map");
    if (!urn::is_area_type(area->urn()))
      throw fail(kind, location, "entity " + std::to_string(location) + " is not an area");
    while (entities.find(next_id) != nullptr) ++next_id;
    Entity h(next_id, type);
    h.set(prop::kX, area->x().value_or(0));
    h.set(prop::kY, area->y().value_or(0));
    h.set(prop::kPosition, location);
    h.set(prop::kStamina, 10000);
    h.set(prop::kHp, 10000);
    h.set(prop::kDamage, 0);
    h.set(prop::kBuriedness, 0);
    h.set(prop::kDirection, 0);
    h.set(prop::kTravelDistance, 0);
    h.set(prop::kPositionHistory, std::vector<std::int32_t>{});
    if (type == ent::kFireBrigade) h.set(prop::kWaterQuantity, options.tank_maximum);
    ids.push_back(next_id);
    entities.insert(std::move(h));
    ++next_id;
  };
  for (EntityId loc : s.fire_brigades) place("firebrigade", ent::kFireBrigade, loc, placement.fire_brigades);
  for (EntityId loc : s.police_forces) place("policeforce", ent::kPoliceForce, loc, placement.police_forces);
  for (EntityId loc : s.ambulance_teams)
    place("ambulanceteam", ent::kAmbulanceTeam, loc, placement.ambulance_teams);
  for (EntityId id : s.fire_stations)
    retype(entities, Entity(building("firestation", id)), ent::kFireStation);
  for (EntityId id : s.police_offices)
    retype(entities, Entity(building("policeoffice", id)), ent::kPoliceOffice);
  for (EntityId id : s.ambulance_centres) {
    retype(entities, Entity(building("ambulancecentre", id)), ent::kAmbulanceCentre);
  }
  for (EntityId loc : s.civilians) place("civilian", ent::kCivilian, loc, placement.civilians);
  return placement;
}

LoadedMap load_map_directory(const std::filesystem::path& dir, const GmlImportOptions& gml,
                             const ScenarioOptions& scenario) {
  std::filesystem::path base = dir;
  if (!std::filesystem::exists(base / "map.gml") && std::filesystem::exists(base / "map" / "map.gml")) {
    base = base / "map";
  }
  LoadedMap out;
  out.map = load_gml_map(base / "map.gml", gml);
  const std::filesystem::path scenario_file = base / "scenario.xml";
  if (std::filesystem::exists(scenario_file)) {
    out.scenario = load_scenario(scenario_file);
    out.has_scenario = true;
    ScenarioOptions options = scenario;
    options.include_hidden = options.include_hidden || gml.include_hidden;
    out.placement = apply_scenario(out.scenario, out.map.entities, options, scenario_file.string());
  }
  return out;
}

}  // namespace rcrs::map
