#include "experiments/experiments.h"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

#include "planner/registry.h"
#include "experiments/district_sampler.h"
#include "experiments/episode.h"
#include "experiments/seed_sequence.h"

namespace rcrs::experiments {

std::vector<ExperimentScenario> sample_scenarios(const std::vector<MapWorld>& maps, const ScenarioSpec& spec,
                                                 std::uint64_t seed) {
  if (spec.per_map <= 0 || spec.buildings <= 0 || spec.agents < 0 || spec.ignitions < 0) {
    throw std::invalid_argument("sample_scenarios: per_map and buildings must be > 0, agents/ignitions >= 0");
  }
  std::vector<ExperimentScenario> out;
  for (std::size_t m = 0; m < maps.size(); ++m) {
    const MapWorld& map = maps[m];
    if (!map.world || static_cast<int>(map.world->buildings().size()) < spec.buildings) continue;
    const DistrictSampler sampler(map.world);
    for (int k = 0; k < spec.per_map; ++k) {
      const auto b = static_cast<std::uint64_t>(spec.buildings);
      std::mt19937_64 district_rng(
          derive_seed(seed, {stream_id(Stream::kDistrict), m, static_cast<std::uint64_t>(k), b}));
      std::mt19937_64 state_rng(
          derive_seed(seed, {stream_id(Stream::kScenario), m, static_cast<std::uint64_t>(k), b}));
      District d = sampler.sample(spec.buildings, district_rng, spec.ignitions);
      ExperimentScenario s;
      s.index = static_cast<int>(out.size());
      s.map = map.name;
      s.district = k;
      s.initial = random_initial_state(*d.world, spec.ignitions, spec.agents, state_rng);
      s.world = std::move(d.world);
      out.push_back(std::move(s));
    }
  }
  if (out.empty()) {
    throw std::invalid_argument("sample_scenarios: no map has " + std::to_string(spec.buildings) +
                                " buildings");
  }
  return out;
}

const EpisodeRow& BatchResult::at(int scenario, int planner, int sample) const {
  const auto np = static_cast<int>(planners.size());
  return rows.at(static_cast<std::size_t>((scenario * np + planner) * samples + sample));
}

std::uint64_t fire_seed(std::uint64_t root, int scenario, int sample) {
  return derive_seed(root, {stream_id(Stream::kFire), static_cast<std::uint64_t>(scenario),
                            static_cast<std::uint64_t>(sample)});
}

std::int64_t planner_seed(std::uint64_t root, int scenario, int planner) {
  return static_cast<std::int64_t>(
      derive_seed(root, {stream_id(Stream::kPlanner), static_cast<std::uint64_t>(scenario),
                         static_cast<std::uint64_t>(planner)}) &
      0x7FFFFFFFULL);
}

BatchResult run_batch(const std::vector<ExperimentScenario>& scenarios,
                      const std::vector<PlannerSpec>& planners, const BatchConfig& config) {
  if (config.samples <= 0 || config.horizon <= 0) {
    throw std::invalid_argument("run_batch: samples and horizon must be > 0");
  }
  const auto& registry = planner::PlannerRegistry::builtin();
  // Validate every spec up front (unknown planner / parameter / value throws here, naming it).
  if (!scenarios.empty()) {
    for (const PlannerSpec& p : planners) (void)registry.create(p.name, scenarios.front().world, p.overrides);
  }

  BatchResult result;
  result.planners = planners;
  result.scenarios = static_cast<int>(scenarios.size());
  result.samples = config.samples;
  const auto np = static_cast<int>(planners.size());
  result.rows.resize(static_cast<std::size_t>(result.scenarios * np * config.samples));

  const auto t0 = std::chrono::steady_clock::now();
  const auto jobs = static_cast<std::size_t>(result.scenarios * np);
  run_parallel(
      jobs, config.threads,
      [&](std::size_t job) {
        const int sc = static_cast<int>(job) / np;
        const int pi = static_cast<int>(job) % np;
        const ExperimentScenario& scenario = scenarios[static_cast<std::size_t>(sc)];
        const PlannerSpec& spec = planners[static_cast<std::size_t>(pi)];
        auto overrides = spec.overrides;
        overrides["seed"] = std::to_string(planner_seed(config.seed, sc, pi));
        std::unique_ptr<planner::Planner> p = registry.create(spec.name, scenario.world, overrides);
        const Simulator sim(scenario.world, config.fire);
        for (int s = 0; s < config.samples; ++s) {
          EpisodeConfig ec;
          ec.horizon = config.horizon;
          ec.fire_seed = fire_seed(config.seed, sc, s);
          ec.plan_budget = config.plan_budget;
          ec.record_steps = config.record_steps;
          const EpisodeResult r = sim.run(*p, scenario.initial, ec);
          EpisodeRow& row = result.rows[static_cast<std::size_t>((sc * np + pi) * config.samples + s)];
          row.scenario = sc;
          row.planner = pi;
          row.sample = s;
          row.average_reward = r.average_reward;
          row.plan_ms_mean = r.plan_ms_total / r.steps;
          row.plan_ms_max = r.plan_ms_max;
          row.model_states_mean = static_cast<double>(r.model_states_total) / r.steps;
          row.invalid_moves = r.invalid_moves;
          row.timeouts = r.timeouts;
          row.invalid_input = r.invalid_input;
          row.final_burning = r.final_burning;
          row.expected_value = r.first_expected_value;
          if (!r.records.empty()) {
            for (const StepRecord& rec : r.records) {
              row.step_model_states.push_back(rec.model_size.states);
              row.step_rewards.push_back(rec.reward);
            }
          }
        }
      },
      config.progress);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

MeanSd mean_sd(const std::vector<double>& values) {
  MeanSd r;
  r.n = static_cast<int>(values.size());
  if (values.empty()) return r;
  double sum = 0;
  for (double v : values) sum += v;
  r.mean = sum / r.n;
  if (r.n > 1) {
    double ss = 0;
    for (double v : values) ss += (v - r.mean) * (v - r.mean);
    r.sd = std::sqrt(ss / (r.n - 1));
  }
  return r;
}

std::vector<PlannerSummary> summarize(const BatchResult& batch, const std::string& reference) {
  std::vector<PlannerSummary> out;
  const auto np = static_cast<int>(batch.planners.size());
  for (int p = 0; p < np; ++p) {
    PlannerSummary s;
    s.label = batch.planners[static_cast<std::size_t>(p)].label;
    std::vector<double> rewards;
    std::vector<double> scenario_means;
    double plan_ms = 0;
    double states = 0;
    for (int sc = 0; sc < batch.scenarios; ++sc) {
      double scenario_sum = 0;
      for (int k = 0; k < batch.samples; ++k) {
        const EpisodeRow& r = batch.at(sc, p, k);
        rewards.push_back(r.average_reward);
        scenario_sum += r.average_reward;
        plan_ms += r.plan_ms_mean;
        states += r.model_states_mean;
        s.invalid_moves += r.invalid_moves;
        s.timeouts += r.timeouts;
        s.invalid_input += r.invalid_input;
      }
      scenario_means.push_back(scenario_sum / batch.samples);
    }
    s.reward = mean_sd(rewards);
    s.sd_scenario_means = mean_sd(scenario_means).sd;
    const double n = std::max(1, s.reward.n);
    s.plan_ms_mean = plan_ms / n;
    s.model_states_mean = states / n;
    out.push_back(s);
  }
  double ref = std::numeric_limits<double>::quiet_NaN();
  for (const auto& s : out) {
    if (s.label == reference) ref = s.reward.mean;
  }
  for (auto& s : out) s.pct_of_reference = 100.0 * s.reward.mean / ref;
  return out;
}

std::vector<PlannerSpec> table1_planners(const planner::FireModel& fire, int horizon, int k) {
  const std::string h = std::to_string(horizon);
  std::ostringstream d, p;
  d << fire.spread_distance_m;
  p << fire.spread_probability;
  return {
      {"random", "random", {}},
      {"sa", "sa", {}},
      {"greedy", "greedy", {{"multi_agent_targets", "false"}}},
      {"spatap", "spatap", {}},
      {"spatap_ext", "spatap_ext", {{"k", std::to_string(k)}, {"multi_agent_targets", "false"}}},
      {"dcop_greedy", "dcop_greedy", {{"multi_agent_targets", "false"}}},
      {"dsa", "dsa", {{"multi_agent_targets", "false"}}},
      {"dsa_distributed", "dsa_distributed", {{"multi_agent_targets", "false"}}},
      {"max_sum", "max_sum", {{"multi_agent_targets", "false"}}},
      {"binary_max_sum", "binary_max_sum", {{"multi_agent_targets", "false"}}},
      {"optimal", "optimal", {{"d", d.str()}, {"p", p.str()}, {"horizon", h}}},
  };
}

std::vector<PlannerSpec> ablation_planners(int k, int fixed_horizon) {
  const std::map<std::string, std::string> base{
      {"k", std::to_string(k)}, {"multi_agent_targets", "false"}, {"horizon", std::to_string(fixed_horizon)}};
  auto with = [&](std::initializer_list<std::pair<const std::string, std::string>> off) {
    auto o = base;
    for (const auto& [key, value] : off) o[key] = value;
    return o;
  };
  return {
      {"full", "spatap_ext", base},
      {"no_clustering", "spatap_ext", with({{"clustering", "false"}})},
      {"no_pruning", "spatap_ext", with({{"pruning", "false"}})},
      {"no_dynamic_horizon", "spatap_ext", with({{"dynamic_horizon", "false"}})},
      {"no_presence_mass", "spatap_ext", with({{"presence_mass", "false"}})},
      {"no_priority_order", "spatap_ext", with({{"priority_order", "false"}})},
      {"all_off", "spatap_ext",
       with({{"clustering", "false"},
             {"pruning", "false"},
             {"dynamic_horizon", "false"},
             {"presence_mass", "false"},
             {"priority_order", "false"}})},
      {"greedy", "greedy", {{"multi_agent_targets", "false"}}},
  };
}

CsvTable episodes_csv(const BatchResult& batch, const std::vector<ExperimentScenario>& scenarios) {
  CsvTable t({"scenario", "map", "district", "planner", "sample", "average_reward", "plan_ms_mean",
              "plan_ms_max", "model_states_mean", "invalid_moves", "timeouts", "invalid_input",
              "final_burning", "expected_value", "vertices", "buildings"});
  for (const EpisodeRow& r : batch.rows) {
    const ExperimentScenario& s = scenarios.at(static_cast<std::size_t>(r.scenario));
    t.add_row({CsvTable::cell(static_cast<long long>(r.scenario)), s.map,
               CsvTable::cell(static_cast<long long>(s.district)),
               batch.planners[static_cast<std::size_t>(r.planner)].label,
               CsvTable::cell(static_cast<long long>(r.sample)), CsvTable::cell(r.average_reward, 8),
               CsvTable::cell(r.plan_ms_mean, 5), CsvTable::cell(r.plan_ms_max, 5),
               CsvTable::cell(r.model_states_mean, 6),
               CsvTable::cell(static_cast<long long>(r.invalid_moves)),
               CsvTable::cell(static_cast<long long>(r.timeouts)),
               CsvTable::cell(static_cast<long long>(r.invalid_input)),
               CsvTable::cell(static_cast<long long>(r.final_burning)), CsvTable::cell(r.expected_value, 8),
               CsvTable::cell(static_cast<long long>(s.world->size())),
               CsvTable::cell(static_cast<long long>(s.world->buildings().size()))});
  }
  return t;
}

CsvTable summary_csv(const std::vector<PlannerSummary>& summary, const std::string& pct_column) {
  CsvTable t({"planner", "episodes", "mean", "sd", "sd_scenario_means", pct_column, "plan_ms_mean",
              "model_states_mean", "invalid_moves", "timeouts", "invalid_input"});
  for (const PlannerSummary& s : summary) {
    t.add_row({s.label, CsvTable::cell(static_cast<long long>(s.reward.n)), CsvTable::cell(s.reward.mean, 6),
               CsvTable::cell(s.reward.sd, 6), CsvTable::cell(s.sd_scenario_means, 6),
               CsvTable::cell(s.pct_of_reference, 6), CsvTable::cell(s.plan_ms_mean, 5),
               CsvTable::cell(s.model_states_mean, 6),
               CsvTable::cell(static_cast<long long>(s.invalid_moves)),
               CsvTable::cell(static_cast<long long>(s.timeouts)),
               CsvTable::cell(static_cast<long long>(s.invalid_input))});
  }
  return t;
}

std::string format_table1(const std::vector<PlannerSummary>& summary) {
  auto pretty = [](const std::string& label) -> std::string {
    if (label == "random") return "Random";
    if (label == "sa") return "SA";
    if (label == "greedy") return "Greedy";
    if (label == "spatap") return "SPATAP";
    if (label == "spatap_ext") return "SPATAP-Ext";
    if (label == "optimal") return "Optimal";
    if (label == "dcop_greedy") return "DCOP-Greedy";
    if (label == "dsa") return "DSA";
    if (label == "dsa_distributed") return "DSA-radio";
    if (label == "max_sum") return "Max-Sum";
    if (label == "binary_max_sum") return "BinaryMaxSum";
    return label;
  };
  constexpr int w = 15;
  std::ostringstream o;
  o << std::fixed;
  for (const auto& s : summary) o << std::setw(w) << pretty(s.label);
  o << '\n';
  for (const auto& s : summary) o << std::setw(w) << std::setprecision(3) << s.reward.mean;
  o << '\n';
  for (const auto& s : summary) {
    std::ostringstream c;
    c << std::fixed << std::setprecision(3) << "± " << s.reward.sd;
    o << std::setw(w + 1) << c.str();  // "±" is two bytes in UTF-8
  }
  o << '\n';
  for (const auto& s : summary) {
    std::ostringstream c;
    c << std::fixed << std::setprecision(2) << s.pct_of_reference << " %";
    o << std::setw(w) << c.str();
  }
  o << '\n';
  return o.str();
}

}  // namespace rcrs::experiments
