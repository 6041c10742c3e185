#include "planner/planner.h"

#include <exception>
#include <stdexcept>

#include "planner/greedy_planner.h"

namespace rcrs::planner {

std::string_view to_string(PlannerStatus status) {
  switch (status) {
    case PlannerStatus::kExact:
      return "exact";
    case PlannerStatus::kApproximate:
      return "approximate";
    case PlannerStatus::kTimeout:
      return "timeout";
    case PlannerStatus::kInvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

std::vector<int> Plan::next_vertices() const {
  std::vector<int> out;
  out.reserve(agents.size());
  for (const AgentPlan& a : agents) {
    out.push_back(a.next_vertex);
  }
  return out;
}

Planner::Planner(std::shared_ptr<const World> world) : world_(std::move(world)) {
  if (!world_) {
    throw std::invalid_argument("Planner: null world");
  }
}

Planner::~Planner() = default;

void Planner::log(LogLevel level, const std::string& line) const {
  if (log_) {
    log_(level, line);
  }
}

Plan Planner::plan(const State& state, const Deadline& deadline) {
  const std::size_t n = state.agent_vertex.size();
  const std::string error = state.validate(*world_);
  if (!error.empty()) {
    Plan p;
    p.status = PlannerStatus::kInvalidInput;
    p.message = error;
    p.agents.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      p.agents[i].next_vertex = world_->valid(state.agent_vertex[i]) ? state.agent_vertex[i] : -1;
    }
    log(LogLevel::kWarn,
        "cycle " + std::to_string(state.cycle) + " " + std::string(name()) + ": invalid input: " + error);
    return p;
  }
  Plan p;
  try {
    p = solve(state, deadline);
  } catch (const std::exception& e) {  // resource limits inside a solver: report, never crash the cycle
    p = Plan{};
    p.status = PlannerStatus::kInvalidInput;
    p.message = std::string(name()) + ": " + e.what();
  }
  p.agents.resize(n);
  // Every agent whose move is missing or invalid gets the greedy fallback, respecting the others' targets.
  std::vector<int> load(static_cast<std::size_t>(world_->size()), 0);
  std::vector<int> missing;
  for (std::size_t i = 0; i < n; ++i) {
    AgentPlan& a = p.agents[i];
    const int from = state.agent_vertex[i];
    const bool ok =
        a.next_vertex == from || (world_->valid(a.next_vertex) && world_->adjacent(from, a.next_vertex));
    if (!ok) {
      missing.push_back(static_cast<int>(i));
    } else if (!a.targets.empty() && world_->valid(a.targets.front())) {
      ++load[static_cast<std::size_t>(a.targets.front())];
    }
  }
  if (!missing.empty()) {
    if (!fallback_) {
      fallback_ = std::make_unique<GreedyAssigner>(*world_);
    }
    const bool multi = params_.has("multi_agent_targets") && params_.get_bool("multi_agent_targets");
    const double water =
        params_.has("water_per_agent_step") ? params_.get_double("water_per_agent_step") : 3000.0;
    fallback_->assign(state, missing, load, multi, water, p.agents);
    for (int i : missing) {
      p.agents[static_cast<std::size_t>(i)].fallback = true;
    }
  }
  if (p.status != PlannerStatus::kInvalidInput && p.status != PlannerStatus::kTimeout &&
      deadline.is_expired() && !missing.empty()) {
    p.status = PlannerStatus::kTimeout;
    if (p.message.empty()) {
      p.message = std::to_string(missing.size()) + " agents planned by the greedy fallback";
    }
  }
  if (p.status == PlannerStatus::kTimeout || p.status == PlannerStatus::kInvalidInput) {
    log(LogLevel::kInfo, "cycle " + std::to_string(state.cycle) + " " + std::string(name()) + ": " +
                             std::string(to_string(p.status)) + ": " + p.message);
  }
  return p;
}

}  // namespace rcrs::planner
