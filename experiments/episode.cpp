#include "experiments/episode.h"

#include <algorithm>
#include <random>
#include <stdexcept>

namespace rcrs::experiments {

Simulator::Simulator(std::shared_ptr<const planner::World> world, planner::FireModel fire)
    : world_(world ? std::move(world) : throw std::invalid_argument("Simulator: null world")),
      dynamics_(world_, fire) {}

EpisodeResult Simulator::run(planner::Planner& planner, const planner::State& initial,
                             const EpisodeConfig& config) const {
  if (config.horizon <= 0) throw std::invalid_argument("Simulator::run: horizon must be > 0");
  if (&planner.world() != world_.get()) {
    throw std::invalid_argument("Simulator::run: planner '" + std::string(planner.name()) +
                                "' was built for another world");
  }
  if (const std::string problem = initial.validate(world()); !problem.empty()) {
    throw std::invalid_argument("Simulator::run: initial state: " + problem);
  }

  std::mt19937_64 fire_rng(config.fire_seed);
  EpisodeResult result;
  planner::State state = initial;
  std::vector<int> next(static_cast<std::size_t>(state.agent_count()));
  for (int t = 0; t < config.horizon; ++t) {
    state.steps_left = config.horizon - t;
    state.cycle = t;
    const planner::Deadline deadline = config.plan_budget.count() > 0
                                           ? planner::Deadline::in(config.plan_budget)
                                           : planner::Deadline::never();
    const auto t0 = std::chrono::steady_clock::now();
    const planner::Plan plan = planner.plan(state, deadline);
    const double plan_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

    for (int i = 0; i < state.agent_count(); ++i) {
      const auto ui = static_cast<std::size_t>(i);
      const int from = state.agent_vertex[ui];
      const int to = ui < plan.agents.size() ? plan.agents[ui].next_vertex : -1;
      if (dynamics_.valid_move(from, to)) {
        next[ui] = to;
      } else {
        next[ui] = from;
        ++result.invalid_moves;
      }
    }
    if (t == 0) result.first_expected_value = plan.expected_value;
    if (plan.status == planner::PlannerStatus::kTimeout) ++result.timeouts;
    if (plan.status == planner::PlannerStatus::kInvalidInput) ++result.invalid_input;

    std::vector<int> said;  // what each agent works on, as a lossless radio would tell the next step
    if (planner.reads_commitments()) {
      said.assign(next.size(), -1);
      for (std::size_t i = 0; i < said.size() && i < plan.agents.size(); ++i) {
        if (!plan.agents[i].targets.empty()) said[i] = plan.agents[i].targets.front();
      }
    }
    state = dynamics_.sample(state, next, fire_rng);
    state.agent_commitment = std::move(said);
    const double reward = dynamics_.reward(state);
    result.total_reward += reward;
    result.plan_ms_total += plan_ms;
    result.plan_ms_max = std::max(result.plan_ms_max, plan_ms);
    result.model_states_total += plan.model_size.states;
    if (config.record_steps) {
      const auto burning = static_cast<int>(std::count(state.burning.begin(), state.burning.end(), 1));
      result.records.push_back({t, reward, plan_ms, plan.model_size, plan.status, burning});
    }
  }
  result.steps = config.horizon;
  result.average_reward = result.total_reward / config.horizon;
  result.final_burning = static_cast<int>(std::count(state.burning.begin(), state.burning.end(), 1));
  result.final_state = std::move(state);
  return result;
}

}  // namespace rcrs::experiments
