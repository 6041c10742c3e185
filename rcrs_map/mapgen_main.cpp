// rcrs-mapgen: writes a generated RCRS city (DIR/map/map.gml, DIR/map/scenario.xml) and a short
// DIR/README.md; `rcrs-mapgen scenario` draws a seeded scenario for an existing GML map (a folder that
// run-game and the mini kernel load: map.gml, linked to the source map, and scenario.xml).

#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <sstream>

#include "rcrs_map/map_error.h"
#include "rcrs_map/map_generator.h"
#include "rcrs_map/scenario_generator.h"

namespace {

/// Options of `rcrs-mapgen scenario`.
struct ScenarioCommand {
  std::string map;
  std::string out;
  std::string recipe;
  std::string fires;
  std::string places = "any";
  std::uint64_t seed = 1;
  int brigades = -1, stations = -1, refuges = -1, hydrants = -1, civilians = -1, police = -1, ambulances = -1;
  std::vector<long> station_at;
  bool copy_map = false;
};

void add_scenario_command(CLI::App& app, ScenarioCommand& c) {
  CLI::App* sub = app.add_subcommand("scenario", "draw a seeded scenario for a GML map");
  sub->add_option("--map", c.map, "map folder (map.gml, or map/map.gml) or a map.gml file")->required();
  sub->add_option("--out", c.out, "output folder: gets map.gml (a link, or --copy-map) and scenario.xml")
      ->required();
  sub->add_option("--recipe", c.recipe, "preset: paper (test map: 8 brigades, station 248, 7-14 fires, no "
                                        "refuge), table2 (5-10 fires), sakae (48 brigades, 3 refuges, 20 fires)");
  sub->add_option("--seed", c.seed, "seed of every random choice")->capture_default_str();
  sub->add_option("--fires", c.fires, "ignitions: N or MIN-MAX");
  sub->add_option("--brigades", c.brigades, "fire brigades");
  sub->add_option("--stations", c.stations, "fire stations at random buildings");
  sub->add_option("--station-at", c.station_at, "fire stations at these buildings (repeatable)");
  sub->add_option("--refuges", c.refuges, "refuges (random buildings)");
  sub->add_option("--hydrants", c.hydrants, "hydrants (random roads)");
  sub->add_option("--civilians", c.civilians, "civilians (random buildings)");
  sub->add_option("--police", c.police, "police forces");
  sub->add_option("--ambulances", c.ambulances, "ambulance teams");
  sub->add_option("--agents-on", c.places, "where agents start: any, roads, buildings")->capture_default_str();
  sub->add_flag("--copy-map", c.copy_map, "copy map.gml instead of linking it");
}

std::filesystem::path gml_of(const std::filesystem::path& p) {
  if (std::filesystem::is_regular_file(p)) return p;
  if (std::filesystem::is_regular_file(p / "map.gml")) return p / "map.gml";
  if (std::filesystem::is_regular_file(p / "map" / "map.gml")) return p / "map" / "map.gml";
  throw rcrs::map::MapError(p.string(), "", 0, "no map.gml here (nor in map/)");
}

rcrs::map::ScenarioRecipe recipe_of(const ScenarioCommand& c) {
  rcrs::map::ScenarioRecipe r = c.recipe.empty() ? rcrs::map::ScenarioRecipe{} : rcrs::map::recipe_by_name(c.recipe);
  if (!c.fires.empty()) {
    const auto dash = c.fires.find('-');
    try {
      r.fires_min = std::stoi(c.fires.substr(0, dash));
      r.fires_max = dash == std::string::npos ? r.fires_min : std::stoi(c.fires.substr(dash + 1));
    } catch (const std::exception&) {
      throw std::invalid_argument("--fires '" + c.fires + "': expected N or MIN-MAX");
    }
  }
  const auto over = [](int v, int& field) { if (v >= 0) field = v; };
  over(c.brigades, r.fire_brigades);
  over(c.stations, r.fire_stations);
  over(c.refuges, r.refuges);
  over(c.hydrants, r.hydrants);
  over(c.civilians, r.civilians);
  over(c.police, r.police_forces);
  over(c.ambulances, r.ambulance_teams);
  if (!c.station_at.empty()) r.station_at.assign(c.station_at.begin(), c.station_at.end());
  r.agent_places = rcrs::map::parse_agent_places(c.places);
  return r;
}

int run_scenario(const ScenarioCommand& c) {
  namespace fs = std::filesystem;
  const fs::path gml = fs::weakly_canonical(fs::absolute(gml_of(c.map)));
  const rcrs::map::GmlMap map = rcrs::map::load_gml_map(gml);
  const rcrs::map::ScenarioRecipe recipe = recipe_of(c);
  const rcrs::map::Scenario s = rcrs::map::generate_scenario(map, recipe, c.seed);
  const fs::path out(c.out);
  fs::create_directories(out);
  const fs::path target = out / "map.gml";
  if (fs::exists(fs::symlink_status(target))) fs::remove(target);
  if (c.copy_map) {
    fs::copy_file(gml, target);
  } else {
    fs::create_symlink(gml, target);
  }
  std::ofstream xml(out / "scenario.xml");
  xml << rcrs::map::write_scenario(s);
  if (!xml) throw rcrs::map::MapError((out / "scenario.xml").string(), "", 0, "cannot write");
  std::cout << "wrote " << out.string() << ": recipe " << recipe.name << ", seed " << c.seed << ", fires "
            << s.fires.size() << ", brigades " << s.fire_brigades.size() << ", stations "
            << s.fire_stations.size() << ", refuges " << s.refuges.size() << ", hydrants " << s.hydrants.size()
            << ", civilians " << s.civilians.size() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  rcrs::map::CityOptions o;
  std::string out;
  std::string name;
  CLI::App app{"rcrs-mapgen: generate an RCRS GML city of blocks and streets, with a scenario"};
  app.add_option("--buildings", o.buildings, "number of buildings (1..100000)")->capture_default_str();
  app.add_option("--seed", o.seed, "seed of every random choice")->capture_default_str();
  app.add_option("--fires", o.fires, "scenario ignitions")->capture_default_str();
  app.add_option("--brigades", o.fire_brigades, "fire brigades (on random roads)")->capture_default_str();
  app.add_option("--stations", o.fire_stations, "fire stations (buildings)")->capture_default_str();
  app.add_option("--refuges", o.refuges, "refuges (buildings)")->capture_default_str();
  app.add_option("--hydrants", o.hydrants, "hydrants (roads)")->capture_default_str();
  app.add_option("--civilians", o.civilians, "civilians (in buildings)")->capture_default_str();
  app.add_option("--police", o.police_forces, "police forces (on roads)")->capture_default_str();
  app.add_option("--ambulances", o.ambulance_teams, "ambulance teams (on roads)")->capture_default_str();
  app.add_option("--block-columns", o.block_columns, "building slots per row of a block")
      ->capture_default_str();
  app.add_option("--street-width", o.street_width_m, "street width, m")->capture_default_str();
  app.add_option("--slot-width", o.slot_width_m, "building slot width, m")->capture_default_str();
  app.add_option("--gap", o.gap_m, "gap between neighbouring buildings, m")->capture_default_str();
  app.add_option("--min-depth", o.min_depth_m, "smallest building depth, m")->capture_default_str();
  app.add_option("--max-depth", o.max_depth_m, "largest building depth, m")->capture_default_str();
  app.add_option("--name", name, "map name for the README (default: the folder name)");
  app.add_option("--out", out, "output folder (gets map/map.gml, map/scenario.xml, README.md)");
  ScenarioCommand scenario;
  add_scenario_command(app, scenario);
  app.require_subcommand(0, 1);
  CLI11_PARSE(app, argc, argv);

  try {
    if (app.got_subcommand("scenario")) return run_scenario(scenario);
    if (out.empty()) throw std::invalid_argument("--out is required (the output folder)");
    const rcrs::map::GeneratedCity city = rcrs::map::generate_city(o);
    rcrs::map::write_city(city, out);
    std::ostringstream cmd;
    for (int i = 1; i < argc; ++i) cmd << (i > 1 ? " " : "") << argv[i];
    if (name.empty()) name = std::filesystem::path(out).filename().string();
    std::ofstream readme(std::filesystem::path(out) / "README.md");
    readme << "# " << name << ": a generated RCRS map\n\n"
           << "Made by the project's own generator (no third-party data), reproducible with:\n\n"
           << "    rcrs-mapgen " << cmd.str() << "\n\n"
           << "- `map/map.gml`: " << city.building_count << " buildings and " << city.road_count << " roads, "
           << city.blocks_x << " x " << city.blocks_y << " blocks of two rows of buildings ("
           << o.block_columns << " slots of " << o.slot_width_m << " m per row, " << o.gap_m
           << " m gaps), streets " << o.street_width_m << " m wide; RCRS GML in metres.\n"
           << "- `map/scenario.xml` (seed " << o.seed << "): fires " << city.scenario.fires.size()
           << ", fire brigades " << city.scenario.fire_brigades.size() << ", fire stations "
           << city.scenario.fire_stations.size() << ", refuges " << city.scenario.refuges.size()
           << ", hydrants " << city.scenario.hydrants.size() << ", civilians "
           << city.scenario.civilians.size() << ".\n\n"
           << "Load it with `rcrs::map::load_map_directory(\"" << out << "\")` or point the kernel's "
           << "`gis.map.dir` at `" << out << "/map`.\n";
    if (!readme)
      throw rcrs::map::MapError((std::filesystem::path(out) / "README.md").string(), "", 0, "cannot write");
    std::cout << "wrote " << out << ": " << city.building_count << " buildings, " << city.road_count
              << " roads\n";
  } catch (const std::exception& e) {
    std::cerr << "rcrs-mapgen: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
