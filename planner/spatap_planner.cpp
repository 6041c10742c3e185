#include "planner/spatap_planner.h"

#include <algorithm>
#include <limits>
#include <set>

namespace rcrs::planner {

double task_reward(const World& world, const State& state, int v) {
  const double total = world.total_building_area_m2();
  const double area = std::max(state.value(world, v), 1e-6);
  return state.weight(v) * area / (total > 0 ? total : area);
}

ValueFunctionPlanner::ValueFunctionPlanner(std::string name, std::shared_ptr<const World> world,
                                           bool presence_mass)
    : Planner(std::move(name), std::move(world)), presence_mass_(presence_mass), graph_(this->world()) {
  params().declare_double("gamma", 0.95, 0.0, 1.0,
                          "discount of the static-task value iteration (ours: 0.95)");
  params().declare_int("horizon", 20, 1, 1000, "fixed planning horizon, sweeps (paper: 20)");
  if (presence_mass_) {
    params().declare_double("tau", 0.1, 1e-6, 100.0,
                            "Boltzmann temperature as a fraction of (max Q - min Q) per state (ours: 0.1)");
  }
}

struct ValueFunctionPlanner::Models {
  double gamma = 0.95;
  std::vector<LocalModel> models;        // per agent planned so far
  std::vector<StaticTaskValues> values;  // per model
  std::vector<Eigen::MatrixXd> factors;  // presence-mass factors of the first models (SPATAP)
};

Plan ValueFunctionPlanner::solve(const State& state, const Deadline& deadline) {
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
  Models m;
  m.gamma = params().get_double("gamma");
  int solved = build_models(state, reward, deadline, m, plan.model_size);
  if (presence_mass_ && solved == n) {
    solved = apply_presence_mass(deadline, m, plan.model_size);
  }
  act_on_values(state, m, solved, plan);
  return plan;
}

int ValueFunctionPlanner::build_models(const State& state, const std::vector<double>& reward,
                                       const Deadline& deadline, Models& m, ModelSize& size) {
  const int horizon = static_cast<int>(params().get_int("horizon"));
  LocalModelOptions opts;
  opts.dynamic_horizon = false;
  opts.horizon = horizon;
  opts.horizon_cap = horizon;
  opts.pruning = false;
  int solved = 0;
  for (int i = 0; i < state.agent_count(); ++i) {
    if (deadline.is_expired()) {
      break;
    }
    m.models.push_back(
        build_local_model(graph_, state.agent_vertex[static_cast<std::size_t>(i)], reward, opts, scratch_));
    m.values.push_back(solve_static_tasks(m.models.back(), m.gamma, nullptr));
    size.states += m.models.back().size();
    size.sweeps += m.models.back().horizon;
    ++size.models;
    ++solved;
  }
  return solved;
}

int ValueFunctionPlanner::apply_presence_mass(const Deadline& deadline, Models& m, ModelSize& size) {
  const double tau = params().get_double("tau");
  const int n = static_cast<int>(m.models.size());
  int max_h = 0;
  for (const LocalModel& model : m.models) {
    max_h = std::max(max_h, model.horizon);
  }
  field_.reset(graph_.node_count(), max_h);
  std::vector<Eigen::MatrixXd> occupancy;
  for (int i = 0; i < n && !deadline.is_expired(); ++i) {
    occupancy.push_back(boltzmann_occupancy(m.models[static_cast<std::size_t>(i)],
                                            m.values[static_cast<std::size_t>(i)], m.gamma, tau));
    field_.add(m.models[static_cast<std::size_t>(i)], occupancy.back());
  }
  if (static_cast<int>(occupancy.size()) != n) {
    return 0;
  }
  for (int i = 0; i < n; ++i) {
    if (deadline.is_expired()) {
      return i;
    }
    const auto ui = static_cast<std::size_t>(i);
    const double f = presence_scale(m.models[ui], m.values[ui]);
    m.factors.push_back(presence_factor(m.models[ui], occupancy[ui], field_, f));
    m.values[ui] = solve_static_tasks(m.models[ui], m.gamma, &m.factors.back());
    size.sweeps += m.models[ui].horizon;
  }
  return n;
}

void ValueFunctionPlanner::act_on_values(const State& state, const Models& m, int solved, Plan& plan) {
  // Act on the value function; agents sharing a vertex do not take the same best move.
  std::set<std::pair<int, int>> taken;  // (from, to)
  for (int i = 0; i < solved; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const LocalModel& model = m.models[ui];
    const Eigen::MatrixXd* factor = ui < m.factors.size() ? &m.factors[ui] : nullptr;
    const Eigen::VectorXd w =
        model.horizon > 0 ? move_values(model, m.values[ui], model.horizon, m.gamma, factor) : model.reward;
    std::vector<int> options{model.start};
    for (const auto& [a, len] : model.adj[static_cast<std::size_t>(model.start)]) {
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
      if (taken.count({from, model.node[static_cast<std::size_t>(o)]}) == 0) {
        choice = o;
        break;
      }
    }
    const int to = model.node[static_cast<std::size_t>(choice)];
    taken.insert({from, to});
    AgentPlan& p = plan.agents[ui];
    p.next_vertex = to;
    for (int t : priority_order(model, w)) {
      p.targets.push_back(model.node[static_cast<std::size_t>(t)]);
    }
  }
}

}  // namespace rcrs::planner
