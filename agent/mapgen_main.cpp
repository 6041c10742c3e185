// rcrs-mapgen: writes a generated RCRS city (DIR/map/map.gml, DIR/map/scenario.xml) and a short
// DIR/README.md.

#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <sstream>

#include "agent/map_error.h"
#include "agent/map_generator.h"

int main(int argc, char** argv) {
  rcrs::agent::CityOptions o;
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
  app.add_option("--out", out, "output folder (gets map/map.gml, map/scenario.xml, README.md)")->required();
  CLI11_PARSE(app, argc, argv);

  try {
    const rcrs::agent::GeneratedCity city = rcrs::agent::generate_city(o);
    rcrs::agent::write_city(city, out);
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
           << "Load it with `rcrs::agent::load_map_directory(\"" << out << "\")` or point the kernel's "
           << "`gis.map.dir` at `" << out << "/map`.\n";
    if (!readme)
      throw rcrs::agent::MapError((std::filesystem::path(out) / "README.md").string(), "", 0, "cannot write");
    std::cout << "wrote " << out << ": " << city.building_count << " buildings, " << city.road_count
              << " roads\n";
  } catch (const std::exception& e) {
    std::cerr << "rcrs-mapgen: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
