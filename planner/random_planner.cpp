#include "planner/random_planner.h"

#include "planner/dynamics.h"

namespace rcrs::planner {

RandomPlanner::RandomPlanner(std::shared_ptr<const World> world) : Planner("random", std::move(world)) {}

Plan RandomPlanner::solve(const State& state, const Deadline& /*deadline*/) {
  if (seeded_version_ != params().version()) {
    rng_.seed(common().seed);
    seeded_version_ = params().version();
  }
  Plan plan;
  plan.status = PlannerStatus::kApproximate;
  plan.agents.resize(state.agent_vertex.size());
  for (std::size_t i = 0; i < state.agent_vertex.size(); ++i) {
    const int here = state.agent_vertex[i];
    const auto nbs = world().neighbours(here);
    const auto choice = static_cast<std::size_t>(uniform01(rng_) * static_cast<double>(nbs.size() + 1));
    plan.agents[i].next_vertex = choice == 0 || choice > nbs.size() ? here : nbs[choice - 1].vertex;
  }
  return plan;
}

}  // namespace rcrs::planner
