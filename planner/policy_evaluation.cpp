#include "planner/policy_evaluation.h"

#include <stdexcept>

namespace rcrs::planner {

double exact_policy_value(const Dynamics& dynamics, Planner& planner, const State& state, int horizon,
                          double gamma, int max_random_buildings) {
  if (horizon <= 0) {
    return 0.0;
  }
  State s = state;
  s.steps_left = horizon;
  const Plan plan = planner.plan(s);
  const std::vector<int> next = plan.next_vertices();
  if (!dynamics.valid_joint_move(s, next)) {
    throw std::logic_error("exact_policy_value: planner '" + std::string(planner.name()) +
                           "' returned an invalid move");
  }
  double value = 0;
  for (FireOutcome& o : dynamics.distribution(s, next, max_random_buildings)) {
    const double r = dynamics.reward(o.burning);
    const double p = o.probability;
    const State child = Dynamics::successor(s, next, std::move(o.burning));
    value += p * (r + gamma * exact_policy_value(dynamics, planner, child, horizon - 1, gamma,
                                                 max_random_buildings));
  }
  return value;
}

}  // namespace rcrs::planner
