#include "planner/planner.h"

#include <cstdint>
#include <exception>
#include <limits>
#include <optional>
#include <stdexcept>

#include "planner/greedy_planner.h"
#include "planner/model_cache.h"
#include "planner/plan_memo.h"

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

Planner::Planner(std::string name, std::shared_ptr<const World> world, const CommonParams& defaults)
    : name_(std::move(name)), world_(std::move(world)), common_(defaults) {
  if (!world_) {
    throw std::invalid_argument("Planner: null world");
  }
  params_.declare_int("seed", static_cast<std::int64_t>(defaults.seed), 0,
                      std::numeric_limits<std::int32_t>::max(), "random seed (deterministic planners ignore it)");
  params_.declare_bool("multi_agent_targets", defaults.multi_agent_targets,
                       "several agents per target up to need / water_per_agent_step (off: one each; planners "
                       "without target coordination: in the greedy fallback)");
  params_.declare_double("water_per_agent_step", defaults.water_per_agent_step, 1.0, 1e9,
                         "water one agent delivers per step (RCRS fire.extinguish.max-sum)");
}

Planner::~Planner() = default;

void Planner::log(LogLevel level, const std::string& line) const {
  if (log_) {
    log_(level, line);
  }
}

namespace {

// The plan for a state that does not fit the world: agents on valid vertices stay, the others get -1.
Plan invalid_input_plan(const World& world, const State& state, const std::string& error) {
  Plan p;
  p.status = PlannerStatus::kInvalidInput;
  p.message = error;
  p.agents.resize(state.agent_vertex.size());
  for (std::size_t i = 0; i < p.agents.size(); ++i) {
    p.agents[i].next_vertex = world.valid(state.agent_vertex[i]) ? state.agent_vertex[i] : -1;
  }
  return p;
}

}  // namespace

Plan Planner::plan(const State& state, const Deadline& deadline) {
  const std::string error = state.validate(*world_);
  if (!error.empty()) {
    log(LogLevel::kWarn,
        "cycle " + std::to_string(state.cycle) + " " + std::string(name()) + ": invalid input: " + error);
    return invalid_input_plan(*world_, state, error);
  }
  common_.seed = static_cast<std::uint64_t>(params_.get_int("seed"));
  common_.multi_agent_targets = params_.get_bool("multi_agent_targets");
  common_.water_per_agent_step = params_.get_double("water_per_agent_step");
  std::optional<PlanKey> key;
  if (memo_ && pure()) {
    key.emplace(*this, state);
    if (std::optional<Plan> hit = memo_->find(*key)) {
      return std::move(*hit);
    }
  }
  Plan p;
  try {
    p = solve(state, deadline);
  } catch (const std::exception& e) {  // resource limits inside a solver: report, never crash the cycle
    p = Plan{};
    p.status = PlannerStatus::kInvalidInput;
    p.message = std::string(name()) + ": " + e.what();
  }
  p.agents.resize(state.agent_vertex.size());
  const std::size_t fallbacks = complete_with_fallback(state, p);
  if (p.status != PlannerStatus::kInvalidInput && p.status != PlannerStatus::kTimeout &&
      deadline.is_expired() && fallbacks > 0) {
    p.status = PlannerStatus::kTimeout;
    if (p.message.empty()) {
      p.message = std::to_string(fallbacks) + " agents planned by the greedy fallback";
    }
  }
  if (key && (p.status == PlannerStatus::kExact || p.status == PlannerStatus::kApproximate) &&
      !deadline.is_expired()) {
    memo_->put(*key, p);
  }
  if (p.status == PlannerStatus::kTimeout || p.status == PlannerStatus::kInvalidInput) {
    log(LogLevel::kInfo, "cycle " + std::to_string(state.cycle) + " " + std::string(name()) + ": " +
                             std::string(to_string(p.status)) + ": " + p.message);
  }
  return p;
}

std::size_t Planner::complete_with_fallback(const State& state, Plan& p) {
  // Every agent whose move is missing or invalid gets the greedy fallback, respecting the others' targets.
  std::vector<int> load(static_cast<std::size_t>(world_->size()), 0);
  std::vector<int> missing;
  for (std::size_t i = 0; i < p.agents.size(); ++i) {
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
  if (missing.empty()) {
    return 0;
  }
  if (!fallback_) {
    fallback_ = std::make_unique<GreedyAssigner>(*world_);
  }
  fallback_->assign(state, missing, load, common_.multi_agent_targets, common_.water_per_agent_step, p.agents);
  for (int i : missing) {
    p.agents[static_cast<std::size_t>(i)].fallback = true;
  }
  return missing.size();
}

ModelCache& Planner::model_cache() {
  if (!cache_) {
    cache_ = std::make_shared<ModelCache>();
  }
  return *cache_;
}

}  // namespace rcrs::planner
