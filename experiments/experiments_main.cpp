// spatap-experiments: the paper's experiments over the Rescue-SPATAP simulator (a thin main over experiments/).
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "experiments/experiment_commands.h"
#include "experiments/map_worlds.h"

namespace {

namespace sim = rcrs::experiments;

void add_common(CLI::App* app, sim::CommonOptions& c) {
  app->add_option("--seed", c.seed, "root seed")->capture_default_str();
  app->add_option("--out", c.out, "output folder for the CSVs")->capture_default_str();
  app->add_option("--threads", c.threads, "worker threads (0 = all cores)")->capture_default_str();
  app->add_option("--budget-ms", c.budget_ms, "planning budget per step in ms (0 = no deadline)")
      ->capture_default_str();
  app->add_flag("!--no-progress", c.progress, "no progress lines on stderr");
  app->add_option("--tag", c.tag, "suffix of the output file names (table1_<tag>.csv)");
}

void add_fire(CLI::App* app, rcrs::planner::FireModel& f) {
  app->add_option("--d", f.spread_distance_m, "fire spread distance d, m")->capture_default_str();
  app->add_option("--p", f.spread_probability, "ignition probability per burning neighbour p")
      ->capture_default_str();
}

void add_scenario(CLI::App* app, sim::ScenarioSpec& s, bool per_map) {
  app->add_option("--buildings", s.buildings, "buildings per district")->capture_default_str();
  app->add_option("--ignitions", s.ignitions, "initial fires")->capture_default_str();
  app->add_option("--agents", s.agents, "agents")->capture_default_str();
  if (per_map) app->add_option("--districts", s.per_map, "districts per map")->capture_default_str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The paper's experiments (Asik & Akin 2016) over the Rescue-SPATAP simulator"};
  app.require_subcommand(1);
  std::string shared_dir = RCRS_DEFAULT_SHARED_DIR;
  app.add_option("--shared", shared_dir, "shared data folder (rcrs-maps/test, rcrs-maps/sakae)")
      ->capture_default_str();
  std::vector<std::string> map_names;
  app.add_option("--maps", map_names,
                 "use only these maps of the default set (test sakae gen-a gen-b gen-c)");

  sim::CommonOptions common;
  sim::Table1Options t1;
  auto* table1 = app.add_subcommand("table1", "Table 1: six planners vs Optimal (paper settings)");
  add_common(table1, common);
  add_scenario(table1, t1.scenarios, true);
  add_fire(table1, t1.fire);
  table1->add_option("--samples", t1.samples, "samples per scenario")->capture_default_str();
  table1->add_option("--horizon", t1.horizon, "steps per episode")->capture_default_str();
  table1->add_option("--k", t1.k, "SPATAP-Ext's k")->capture_default_str();
  table1->add_option("--planners", t1.planners,
                     "subset: random sa greedy spatap spatap_ext dcop_greedy dsa dsa_distributed max_sum "
                     "binary_max_sum optimal");

  sim::ScalabilityOptions sc;
  auto* scal =
      app.add_subcommand("scalability", "reward vs buildings; planning time vs buildings and agents");
  add_common(scal, common);
  add_fire(scal, sc.fire);
  scal->add_option("--sizes", sc.buildings, "district sizes (buildings)")->capture_default_str();
  scal->add_option("--agents", sc.agents, "agents of the size sweep")->capture_default_str();
  scal->add_option("--ignitions", sc.ignitions, "initial fires")->capture_default_str();
  scal->add_option("--runs", sc.runs, "runs per size")->capture_default_str();
  scal->add_option("--horizon", sc.horizon, "steps per run")->capture_default_str();
  scal->add_option("--agent-counts", sc.agent_counts, "agent counts of the agents sweep")
      ->capture_default_str();
  scal->add_option("--agents-sweep-buildings", sc.agents_sweep_buildings, "district size of the agents sweep")
      ->capture_default_str();
  scal->add_option("--agents-sweep-runs", sc.agents_sweep_runs, "runs per agent count")
      ->capture_default_str();
  scal->add_option("--planners", sc.planners, "planners")->capture_default_str();

  sim::StateSpaceOptions ss;
  auto* state = app.add_subcommand("statespace", "approximate model size per step, SPATAP vs SPATAP-Ext");
  add_common(state, common);
  add_scenario(state, ss.scenarios, false);
  add_fire(state, ss.fire);
  state->add_option("--scenarios", ss.scenarios.per_map, "scenarios (paper: one)")->capture_default_str();
  state->add_option("--runs", ss.runs, "runs of each scenario")->capture_default_str();
  state->add_option("--horizon", ss.horizon, "steps per run")->capture_default_str();
  state->add_option("--map", ss.map, "map to cut the district from (default: first large enough)");

  sim::AblationOptions ab;
  auto* abl = app.add_subcommand("ablation", "SPATAP-Ext with each approximation switched off in turn");
  add_common(abl, common);
  add_scenario(abl, ab.scenarios, true);
  add_fire(abl, ab.fire);
  abl->add_option("--samples", ab.samples, "samples per scenario")->capture_default_str();
  abl->add_option("--horizon", ab.horizon, "steps per episode")->capture_default_str();
  abl->add_option("--fixed-horizon", ab.fixed_horizon, "horizon when the dynamic horizon is off")
      ->capture_default_str();

  CLI11_PARSE(app, argc, argv);

  try {
    std::vector<std::string> notes;
    std::vector<sim::MapWorld> maps = sim::default_map_set(shared_dir, 50.0, &notes);
    for (const auto& n : notes) std::cerr << "note: " << n << "\n";
    if (!map_names.empty()) {
      std::vector<sim::MapWorld> chosen;
      for (const auto& name : map_names) {
        bool found = false;
        for (const auto& m : maps) {
          if (m.name == name) {
            chosen.push_back(m);
            found = true;
          }
        }
        if (!found) throw std::invalid_argument("--maps: unknown map '" + name + "'");
      }
      maps = std::move(chosen);
    }
    std::cerr << "maps:";
    for (const auto& m : maps) {
      std::cerr << ' ' << m.name << " (" << m.world->buildings().size() << " buildings, " << m.world->size()
                << " vertices)";
    }
    std::cerr << "\n";

    if (*table1) sim::run_table1(common, t1, maps, std::cout, std::cerr);
    if (*scal) sim::run_scalability(common, sc, maps, std::cout, std::cerr);
    if (*state) sim::run_statespace(common, ss, maps, std::cout, std::cerr);
    if (*abl) sim::run_ablation(common, ab, maps, std::cout, std::cerr);
    std::cerr << "CSVs written to " << common.out.string() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "spatap-experiments: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
