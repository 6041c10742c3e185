#include "experiments/map_worlds.h"

#include "rcrs_map/gml_map.h"
#include "rcrs_map/planning_graph.h"
#include "rcrs_map/scenario.h"

namespace rcrs::experiments {
namespace {

map::PlanningGraphOptions graph_options(double near_radius_m) {
  map::PlanningGraphOptions o;
  o.near_radius_m = near_radius_m;
  o.centres_flammable = false;  // resq-fire.cfg: refuges and centres are inflammable
  return o;
}

}  // namespace

std::vector<GeneratedMapSpec> default_generated_maps() {
  std::vector<GeneratedMapSpec> out;
  {
    GeneratedMapSpec s{"gen-a", {}};
    s.options.buildings = 200;
    s.options.seed = 101;
    s.options.block_columns = 4;
    s.options.street_width_m = 8;
    s.options.slot_width_m = 10;
    s.options.min_depth_m = 8;
    s.options.max_depth_m = 14;
    out.push_back(s);
  }
  {
    GeneratedMapSpec s{"gen-b", {}};
    s.options.buildings = 600;
    s.options.seed = 202;
    s.options.block_columns = 6;
    s.options.street_width_m = 12;
    s.options.slot_width_m = 14;
    s.options.gap_m = 2;
    s.options.min_depth_m = 10;
    s.options.max_depth_m = 20;
    s.options.refuges = 2;
    out.push_back(s);
  }
  {
    GeneratedMapSpec s{"gen-c", {}};
    s.options.buildings = 1200;
    s.options.seed = 303;
    s.options.block_columns = 8;
    s.options.street_width_m = 6;
    s.options.slot_width_m = 8;
    s.options.gap_m = 1;
    s.options.min_depth_m = 6;
    s.options.max_depth_m = 12;
    s.options.refuges = 3;
    s.options.fire_stations = 2;
    out.push_back(s);
  }
  return out;
}

MapWorld load_map_world(const std::string& name, const std::filesystem::path& dir, double near_radius_m) {
  const map::LoadedMap loaded = map::load_map_directory(dir);
  const map::PlanningGraph graph =
      map::PlanningGraph::build(loaded.map.entities, graph_options(near_radius_m));
  return {name, graph.world()};
}

MapWorld generated_map_world(const GeneratedMapSpec& spec, double near_radius_m) {
  const map::GeneratedCity city = map::generate_city(spec.options);
  map::GmlMap map = map::parse_gml_map(city.gml, spec.name + "/map.gml");
  map::apply_scenario(city.scenario, map.entities, {}, spec.name + "/scenario.xml");
  const map::PlanningGraph graph = map::PlanningGraph::build(map.entities, graph_options(near_radius_m));
  return {spec.name, graph.world()};
}

std::vector<MapWorld> default_map_set(const std::filesystem::path& shared_dir, double near_radius_m,
                                      std::vector<std::string>* notes) {
  std::vector<MapWorld> out;
  for (const char* name : {"test", "sakae"}) {
    const std::filesystem::path dir = shared_dir / "rcrs-maps" / name / "map";
    if (std::filesystem::exists(dir / "map.gml")) {
      out.push_back(load_map_world(name, dir, near_radius_m));
    } else if (notes) {
      notes->push_back(std::string("map '") + name + "' skipped: " + dir.string() + " not found");
    }
  }
  for (const GeneratedMapSpec& g : default_generated_maps()) {
    if (out.size() >= 5) break;
    out.push_back(generated_map_world(g, near_radius_m));
  }
  // Without the shared maps, more generated cities fill the five slots.
  for (int extra = 0; out.size() < 5; ++extra) {
    GeneratedMapSpec g{"gen-x" + std::to_string(extra), {}};
    g.options.buildings = 300;
    g.options.seed = 900 + static_cast<std::uint64_t>(extra);
    out.push_back(generated_map_world(g, near_radius_m));
  }
  return out;
}

}  // namespace rcrs::experiments
