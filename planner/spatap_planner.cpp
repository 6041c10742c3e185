#include "planner/spatap_planner.h"

#include <algorithm>
#include <limits>
#include <set>

namespace rcrs::planner {

double task_reward(const World& world, const State& state, int v) {
  const double total = world.total_building_area_m2();
  const double area = std::max(world.vertex(v).area_m2, 1e-6);
  return state.weight(v) * area / (total > 0 ? total : area);
}

ValueFunctionPlanner::ValueFunctionPlanner(std::shared_ptr<const World> world, bool presence_mass)
    : Planner(std::move(world)), presence_mass_(presence_mass), graph_(this->world()) {
  params().declare_int("seed", 1, 0, std::numeric_limits<std::int32_t>::max(),
                       "random seed (unused: deterministic)");
  params().declare_double("gamma", 0.95, 0.0, 1.0,
                          "discount of the static-task value iteration (ours: 0.95)");
  params().declare_int("horizon", 20, 1, 1000, "fixed planning horizon, sweeps (paper: 20)");
  if (presence_mass_) {
    params().declare_double("tau", 0.1, 1e-6, 100.0,
                            "Boltzmann temperature as a fraction of (max Q - min Q) per state (ours: 0.1)");
  }
  params().declare_bool("multi_agent_targets", false,
                        "fallback: several agents per target up to the water need");
  params().declare_double("water_per_agent_step", 3000.0, 1.0, 1e9,
                          "water one agent delivers per step (RCRS fire.extinguish.max-sum)");
}

Plan ValueFunctionPlanner::solve(const State& state, const Deadline& deadline) {
  const double gamma = params().get_double("gamma");
  const int horizon = static_cast<int>(params().get_int("horizon"));
  const double tau = presence_mass_ ? params().get_double("tau") : 0.1;
  const int n = state.agent_count();
  Plan plan;
  plan.status = PlannerStatus::kApproximate;
  plan.agents.resize(static_cast<std::size_t>(n));
  std::vector<double> reward(static_cast<std::size_t>(graph_.node_count()), 0.0);
  bool any_task = false;
  for (int b : world().buildings()) {
    if (state.is_burning(b) && state.weight(b) > 0) {
      reward[static_cast<std::size_t>(b)] = task_reward(world(), state, b);
      any_task = true;
    }
  }
  if (!any_task) {
    for (int i = 0; i < n; ++i) {
      plan.agents[static_cast<std::size_t>(i)].next_vertex = state.agent_vertex[static_cast<std::size_t>(i)];
    }
    return plan;
  }
  LocalModelOptions opts;
  opts.dynamic_horizon = false;
  opts.horizon = horizon;
  opts.horizon_cap = horizon;
  opts.pruning = false;
  std::vector<LocalModel> models;
  std::vector<StaticTaskValues> values;
  std::vector<Eigen::MatrixXd> factors;
  int solved = 0;
  for (int i = 0; i < n; ++i) {
    if (deadline.is_expired()) {
      break;
    }
    models.push_back(
        build_local_model(graph_, state.agent_vertex[static_cast<std::size_t>(i)], reward, opts, scratch_));
    values.push_back(solve_static_tasks(models.back(), gamma, nullptr));
    plan.model_size.states += models.back().size();
    plan.model_size.sweeps += models.back().horizon;
    ++plan.model_size.models;
    ++solved;
  }
  if (presence_mass_ && solved == n) {
    int max_h = 0;
    for (const LocalModel& m : models) {
      max_h = std::max(max_h, m.horizon);
    }
    field_.reset(graph_.node_count(), max_h);
    std::vector<Eigen::MatrixXd> occupancy;
    for (int i = 0; i < n && !deadline.is_expired(); ++i) {
      occupancy.push_back(boltzmann_occupancy(models[static_cast<std::size_t>(i)],
                                              values[static_cast<std::size_t>(i)], gamma, tau));
      field_.add(models[static_cast<std::size_t>(i)], occupancy.back());
    }
    if (static_cast<int>(occupancy.size()) == n) {
      for (int i = 0; i < n; ++i) {
        if (deadline.is_expired()) {
          solved = i;
          break;
        }
        const auto ui = static_cast<std::size_t>(i);
        const double f = presence_scale(models[ui], values[ui]);
        factors.push_back(presence_factor(models[ui], occupancy[ui], field_, f));
        values[ui] = solve_static_tasks(models[ui], gamma, &factors.back());
        plan.model_size.sweeps += models[ui].horizon;
      }
    } else {
      solved = 0;
    }
  }
  // Act on the value function; agents sharing a vertex do not take the same best move.
  std::set<std::pair<int, int>> taken;  // (from, to)
  for (int i = 0; i < solved; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const LocalModel& m = models[ui];
    const Eigen::MatrixXd* factor = ui < factors.size() ? &factors[ui] : nullptr;
    const Eigen::VectorXd w = m.horizon > 0 ? move_values(m, values[ui], m.horizon, gamma, factor) : m.reward;
    std::vector<int> options{m.start};
    for (const auto& [a, len] : m.adj[static_cast<std::size_t>(m.start)]) {
      options.push_back(a);
    }
    std::stable_sort(options.begin(), options.end(), [&](int x, int y) { return w[x] > w[y]; });
    if (w[options.front()] <= 0) {
      continue;  // nothing within the horizon: greedy fallback
    }
    const int from = state.agent_vertex[ui];
    int choice = options.front();
    for (int o : options) {
      if (w[o] <= 0) {
        break;
      }
      if (taken.count({from, m.node[static_cast<std::size_t>(o)]}) == 0) {
        choice = o;
        break;
      }
    }
    const int to = m.node[static_cast<std::size_t>(choice)];
    taken.insert({from, to});
    AgentPlan& p = plan.agents[ui];
    p.next_vertex = to;
    for (int t : priority_order(m, w)) {
      p.targets.push_back(m.node[static_cast<std::size_t>(t)]);
    }
  }
  return plan;
}

}  // namespace rcrs::planner
