#include "experiments/experiment_commands.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iomanip>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <sstream>
#include <stdexcept>

#include "experiments/district_sampler.h"
#include "experiments/seed_sequence.h"

namespace rcrs::experiments {
namespace {

using Cell = long long;

BatchConfig batch_config(const CommonOptions& common, int horizon, int samples,
                         const planner::FireModel& fire) {
  BatchConfig c;
  c.horizon = horizon;
  c.samples = samples;
  c.fire = fire;
  c.seed = common.seed;
  c.threads = common.threads;
  c.plan_budget = std::chrono::microseconds(static_cast<std::int64_t>(common.budget_ms * 1000.0));
  return c;
}

std::string fire_text(const planner::FireModel& fire) {
  std::ostringstream o;
  o << "d = " << fire.spread_distance_m << " m, p = " << fire.spread_probability;
  return o.str();
}

std::vector<PlannerSpec> select(const std::vector<PlannerSpec>& all, const std::vector<std::string>& labels) {
  if (labels.empty()) return all;
  std::vector<PlannerSpec> out;
  for (const std::string& l : labels) {
    auto it = std::find_if(all.begin(), all.end(), [&](const PlannerSpec& p) { return p.label == l; });
    if (it == all.end()) throw std::invalid_argument("unknown planner '" + l + "' for this experiment");
    out.push_back(*it);
  }
  return out;
}

/// Paper-setting spec of one registry planner for the sweeps (fixed horizon for sa/spatap, k for spatap_ext).
PlannerSpec sweep_planner(const std::string& name, int horizon, const planner::FireModel& fire, int k) {
  for (const PlannerSpec& p : table1_planners(fire, horizon, k)) {
    if (p.label == name) return p;
  }
  return {name, name, {}};
}

}  // namespace

std::filesystem::path output_path(const CommonOptions& common, const std::string& stem,
                                  const std::string& ext) {
  return common.out / (common.tag.empty() ? stem + ext : stem + "_" + common.tag + ext);
}

std::vector<ExperimentScenario> sample_scenario_runs(const std::vector<MapWorld>& maps,
                                                     const ScenarioSpec& spec, int runs, std::uint64_t seed) {
  std::vector<std::size_t> eligible;
  for (std::size_t m = 0; m < maps.size(); ++m) {
    if (maps[m].world && static_cast<int>(maps[m].world->buildings().size()) >= spec.buildings)
      eligible.push_back(m);
  }
  if (eligible.empty()) {
    throw std::invalid_argument("no map has " + std::to_string(spec.buildings) + " buildings");
  }
  std::vector<std::unique_ptr<DistrictSampler>> samplers;
  for (std::size_t m : eligible) samplers.push_back(std::make_unique<DistrictSampler>(maps[m].world));
  std::vector<ExperimentScenario> out;
  const auto b = static_cast<std::uint64_t>(spec.buildings);
  const auto a = static_cast<std::uint64_t>(spec.agents);
  for (int r = 0; r < runs; ++r) {
    const std::size_t e = static_cast<std::size_t>(r) % eligible.size();
    const std::size_t m = eligible[e];
    const int k = r / static_cast<int>(eligible.size());
    std::mt19937_64 district_rng(
        derive_seed(seed, {stream_id(Stream::kDistrict), m, static_cast<std::uint64_t>(k), b, a}));
    std::mt19937_64 state_rng(
        derive_seed(seed, {stream_id(Stream::kScenario), m, static_cast<std::uint64_t>(k), b, a}));
    District d = samplers[e]->sample(spec.buildings, district_rng, spec.ignitions);
    ExperimentScenario s;
    s.index = r;
    s.map = maps[m].name;
    s.district = k;
    s.initial = random_initial_state(*d.world, spec.ignitions, spec.agents, state_rng);
    s.world = std::move(d.world);
    out.push_back(std::move(s));
  }
  return out;
}

ProgressFn progress_printer(const std::string& tag, std::ostream& err) {
  struct State {
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    std::chrono::steady_clock::time_point last{};
  };
  auto st = std::make_shared<State>();
  return [tag, &err, st](std::size_t done, std::size_t total) {
    const auto now = std::chrono::steady_clock::now();
    if (done != total && now - st->last < std::chrono::seconds(2)) return;
    st->last = now;
    const double elapsed = std::chrono::duration<double>(now - st->start).count();
    const double eta =
        done > 0 ? elapsed * static_cast<double>(total - done) / static_cast<double>(done) : 0.0;
    err << "[" << tag << "] " << done << "/" << total << " jobs ("
        << (100 * done / std::max<std::size_t>(1, total)) << " %), " << std::fixed << std::setprecision(1)
        << elapsed << " s elapsed, eta " << eta << " s" << std::defaultfloat << std::endl;
  };
}

std::vector<PlannerSummary> run_table1(const CommonOptions& common, const Table1Options& options,
                                       const std::vector<MapWorld>& maps, std::ostream& out,
                                       std::ostream& err) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<ExperimentScenario> scenarios = sample_scenarios(maps, options.scenarios, common.seed);
  const std::vector<PlannerSpec> planners =
      select(table1_planners(options.fire, options.horizon, options.k), options.planners);
  BatchConfig config = batch_config(common, options.horizon, options.samples, options.fire);
  if (common.progress) config.progress = progress_printer("table1", err);
  const BatchResult batch = run_batch(scenarios, planners, config);
  const std::vector<PlannerSummary> summary = summarize(batch, "optimal");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  summary_csv(summary, "pct_optimal").write_file(output_path(common, "table1", ".csv"));
  episodes_csv(batch, scenarios).write_file(output_path(common, "table1_episodes", ".csv"));

  // Per scenario and planner: mean reward, and Optimal's exact expected average reward as a cross-check.
  CsvTable per_scenario({"scenario", "map", "district", "vertices", "buildings", "planner", "samples", "mean",
                         "sd", "optimal_expected_average"});
  const auto np = static_cast<int>(planners.size());
  const auto opt = std::find_if(planners.begin(), planners.end(),
                                [](const PlannerSpec& p) { return p.label == "optimal"; });
  for (const ExperimentScenario& s : scenarios) {
    double expected = std::numeric_limits<double>::quiet_NaN();
    if (opt != planners.end())
      expected =
          batch.at(s.index, static_cast<int>(opt - planners.begin()), 0).expected_value / options.horizon;
    for (int p = 0; p < np; ++p) {
      std::vector<double> v;
      for (int k = 0; k < batch.samples; ++k) v.push_back(batch.at(s.index, p, k).average_reward);
      const MeanSd ms = mean_sd(v);
      per_scenario.add_row(
          {CsvTable::cell(static_cast<Cell>(s.index)), s.map, CsvTable::cell(static_cast<Cell>(s.district)),
           CsvTable::cell(static_cast<Cell>(s.world->size())),
           CsvTable::cell(static_cast<Cell>(s.world->buildings().size())),
           planners[static_cast<std::size_t>(p)].label, CsvTable::cell(static_cast<Cell>(ms.n)),
           CsvTable::cell(ms.mean, 6), CsvTable::cell(ms.sd, 6), CsvTable::cell(expected, 6)});
    }
  }
  per_scenario.write_file(output_path(common, "table1_scenarios", ".csv"));

  std::ostringstream report;
  std::map<std::string, int> per_map;
  double vertices = 0;
  for (const auto& s : scenarios) {
    ++per_map[s.map];
    vertices += s.world->size();
  }
  report << "Table 1: average reward per step (mean ± sd over "
         << scenarios.size() * static_cast<std::size_t>(options.samples)
         << " episodes per planner) and % of optimal\n";
  report << scenarios.size() << " scenarios (";
  bool first = true;
  for (const auto& m : maps) {
    if (!per_map.count(m.name)) continue;
    report << (first ? "" : ", ") << per_map[m.name] << " from " << m.name;
    first = false;
  }
  report << "), " << options.scenarios.buildings << " buildings (mean " << std::fixed << std::setprecision(1)
         << vertices / static_cast<double>(scenarios.size()) << std::defaultfloat << " vertices), "
         << options.scenarios.ignitions << " ignitions, " << options.scenarios.agents << " agents, "
         << fire_text(options.fire) << ", horizon " << options.horizon << ", k = " << options.k << ", "
         << options.samples << " samples per scenario, seed " << common.seed << "\n\n";
  report << format_table1(summary) << "\n";
  report << "plan time per step (ms):";
  for (const auto& s : summary) report << ' ' << s.label << '=' << std::setprecision(4) << s.plan_ms_mean;
  report << "\nmoves replaced by stay: ";
  for (const auto& s : summary) report << ' ' << s.label << '=' << s.invalid_moves;
  report << "\nwhole run: " << std::fixed << std::setprecision(1) << seconds << " s wall-clock on "
         << resolve_thread_count(common.threads) << " threads (whole-process timing of the batch)\n";
  out << report.str();
  std::filesystem::create_directories(common.out);
  std::ofstream txt(output_path(common, "table1", ".txt"));
  txt << report.str();
  return summary;
}

void run_scalability(const CommonOptions& common, const ScalabilityOptions& options,
                     const std::vector<MapWorld>& maps, std::ostream& out, std::ostream& err) {
  CsvTable table({"sweep", "buildings", "agents", "planner", "run", "map", "vertices", "avg_reward",
                  "plan_ms_mean", "plan_ms_max", "model_states_mean"});
  std::vector<PlannerSpec> planners;
  for (const std::string& n : options.planners)
    planners.push_back(sweep_planner(n, 20, options.fire, options.k));

  auto sweep = [&](const std::string& name, int buildings, int agents, int runs) {
    const ScenarioSpec spec{buildings, options.ignitions, agents, 1};
    const std::vector<ExperimentScenario> scenarios = sample_scenario_runs(maps, spec, runs, common.seed);
    BatchConfig config = batch_config(common, options.horizon, 1, options.fire);
    if (common.progress) {
      config.progress = progress_printer(
          "scalability " + name + " b=" + std::to_string(buildings) + " a=" + std::to_string(agents), err);
    }
    const BatchResult batch = run_batch(scenarios, planners, config);
    for (const EpisodeRow& r : batch.rows) {
      const ExperimentScenario& s = scenarios[static_cast<std::size_t>(r.scenario)];
      table.add_row(
          {name, CsvTable::cell(static_cast<Cell>(buildings)), CsvTable::cell(static_cast<Cell>(agents)),
           planners[static_cast<std::size_t>(r.planner)].label, CsvTable::cell(static_cast<Cell>(r.scenario)),
           s.map, CsvTable::cell(static_cast<Cell>(s.world->size())), CsvTable::cell(r.average_reward, 8),
           CsvTable::cell(r.plan_ms_mean, 5), CsvTable::cell(r.plan_ms_max, 5),
           CsvTable::cell(r.model_states_mean, 6)});
    }
    out << name << " sweep, " << buildings << " buildings, " << agents << " agents, " << runs << " runs ("
        << std::fixed << std::setprecision(1) << batch.seconds << " s):" << std::defaultfloat;
    for (const PlannerSummary& ps : summarize(batch, "")) {
      out << "  " << ps.label << " " << std::fixed << std::setprecision(3) << ps.reward.mean << " ("
          << std::setprecision(3) << ps.plan_ms_mean << " ms)" << std::defaultfloat;
    }
    out << std::endl;
  };

  for (int b : options.buildings) sweep("buildings", b, options.agents, options.runs);
  for (int a : options.agent_counts)
    sweep("agents", options.agents_sweep_buildings, a, options.agents_sweep_runs);
  table.write_file(output_path(common, "scalability", ".csv"));
}

void run_statespace(const CommonOptions& common, const StateSpaceOptions& options,
                    const std::vector<MapWorld>& maps, std::ostream& out, std::ostream& err) {
  std::vector<MapWorld> chosen = maps;
  if (!options.map.empty()) {
    chosen.clear();
    for (const auto& m : maps) {
      if (m.name == options.map) chosen.push_back(m);
    }
    if (chosen.empty()) throw std::invalid_argument("statespace: unknown map '" + options.map + "'");
  }
  const std::vector<ExperimentScenario> scenarios =
      sample_scenario_runs(chosen, options.scenarios, options.scenarios.per_map, common.seed);
  const std::vector<PlannerSpec> planners{sweep_planner("spatap", 20, options.fire, options.k),
                                          sweep_planner("spatap_ext", 20, options.fire, options.k)};
  BatchConfig config = batch_config(common, options.horizon, options.runs, options.fire);
  config.record_steps = true;
  if (common.progress) config.progress = progress_printer("statespace", err);
  const BatchResult batch = run_batch(scenarios, planners, config);

  CsvTable table({"scenario", "map", "run", "step", "planner", "model_states", "reward"});
  std::vector<double> total(planners.size(), 0.0);
  for (const EpisodeRow& r : batch.rows) {
    for (std::size_t t = 0; t < r.step_model_states.size(); ++t) {
      table.add_row(
          {CsvTable::cell(static_cast<Cell>(r.scenario)), scenarios[static_cast<std::size_t>(r.scenario)].map,
           CsvTable::cell(static_cast<Cell>(r.sample)), CsvTable::cell(static_cast<Cell>(t)),
           planners[static_cast<std::size_t>(r.planner)].label,
           CsvTable::cell(static_cast<Cell>(r.step_model_states[t])), CsvTable::cell(r.step_rewards[t], 8)});
      total[static_cast<std::size_t>(r.planner)] += static_cast<double>(r.step_model_states[t]);
    }
  }
  table.write_file(output_path(common, "statespace", ".csv"));
  const double steps = static_cast<double>(batch.rows.size() / planners.size()) * options.horizon;
  out << "state space: " << scenarios.size() << " scenario(s) of " << options.scenarios.buildings
      << " buildings (" << scenarios.front().world->size() << " vertices, map " << scenarios.front().map
      << "), " << options.scenarios.agents << " agents, " << options.runs << " runs x " << options.horizon
      << " steps\n";
  for (std::size_t p = 0; p < planners.size(); ++p) {
    out << "  " << planners[p].label << ": mean model size per step " << std::fixed << std::setprecision(1)
        << total[p] / steps << std::defaultfloat << " states\n";
  }
  if (total[1] > 0) {
    out << "  ratio spatap / spatap_ext: " << std::fixed << std::setprecision(1) << total[0] / total[1]
        << std::defaultfloat << "\n";
  }
}

std::vector<PlannerSummary> run_ablation(const CommonOptions& common, const AblationOptions& options,
                                         const std::vector<MapWorld>& maps, std::ostream& out,
                                         std::ostream& err) {
  const std::vector<ExperimentScenario> scenarios = sample_scenarios(maps, options.scenarios, common.seed);
  const std::vector<PlannerSpec> planners = ablation_planners(options.k, options.fixed_horizon);
  BatchConfig config = batch_config(common, options.horizon, options.samples, options.fire);
  if (common.progress) config.progress = progress_printer("ablation", err);
  const BatchResult batch = run_batch(scenarios, planners, config);
  const std::vector<PlannerSummary> summary = summarize(batch, "full");
  summary_csv(summary, "pct_of_full").write_file(output_path(common, "ablation_summary", ".csv"));
  episodes_csv(batch, scenarios).write_file(output_path(common, "ablation_episodes", ".csv"));
  out << "ablation: " << scenarios.size() << " scenarios of " << options.scenarios.buildings << " buildings, "
      << options.scenarios.agents << " agents, " << options.scenarios.ignitions << " ignitions, horizon "
      << options.horizon << ", " << options.samples << " samples (" << std::fixed << std::setprecision(1)
      << batch.seconds << " s)\n";
  for (const PlannerSummary& s : summary) {
    out << "  " << std::left << std::setw(20) << s.label << std::right << std::setprecision(3)
        << s.reward.mean << " ± " << s.reward.sd << "  " << std::setprecision(1) << s.pct_of_reference
        << " %  " << std::setprecision(3) << s.plan_ms_mean << " ms/step  " << std::setprecision(1)
        << s.model_states_mean << " states/step\n";
  }
  out << std::defaultfloat;
  return summary;
}

}  // namespace rcrs::experiments
