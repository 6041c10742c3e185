#include "agent/target_selector.h"

#include <algorithm>

#include "agent/radio_room.h"
#include "rcrs_protocol/logging.h"

namespace rcrs::agent {

namespace {

/// Brigade `brigade`'s entry of assignment `a`, or null when it has none.
const Assignment* assignment_of(const AssignmentMessage& a, EntityId brigade) {
  const auto it = std::find_if(a.assignments.begin(), a.assignments.end(),
                               [&](const Assignment& x) { return x.brigade == brigade; });
  return it == a.assignments.end() ? nullptr : &*it;
}

}  // namespace

std::vector<EntityId> TargetChoice::planned_fires() const {
  std::vector<EntityId> out;
  if (targets == nullptr) return out;
  for (const auto& [fb, list] : *targets) out.insert(out.end(), list.begin(), list.end());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

TargetSelector::TargetSelector(TeamPlanner* planner, SelectorSettings settings,
                               std::shared_ptr<const map::PlanningGraph> graph,
                               std::shared_ptr<spdlog::logger> logger)
    : planner_(planner),
      settings_(settings),
      graph_(std::move(graph)),
      log_(or_null_logger(std::move(logger))) {}

void TargetSelector::take(const WorldModel& world, const TeamPlan& p, SharedTargets targets,
                          TargetChoice& c) const {
  c.target = p.target_of(world.self());
  c.status = std::string(planner::to_string(p.status));
  c.plan_ms = p.plan_ms;
  c.fires = p.fires;
  c.searchers.clear();
  for (const auto& [fb, list] : p.targets) {
    if (list.empty()) c.searchers.push_back(fb);
  }
  if (targets == nullptr) targets = std::make_shared<const TeamTargets>(p.targets.begin(), p.targets.end());
  c.targets = std::move(targets);
  c.own_step.reset();
  if (const auto it = p.steps.find(world.self()); it != p.steps.end()) c.own_step = it->second;
  c.held = p.held;
  if (p.status == planner::PlannerStatus::kInvalidInput) c.warning = p.message;
}

PlanKey TargetSelector::key_now(const WorldModel& world, TeamState& input) const {
  input = planner_->team_state(world, world.active_brigades());
  return PlanKey::of(input.state, input.order, *graph_, world, settings_.keep);
}

bool TargetSelector::reuse_now(const WorldModel& world, TargetChoice& c) {
  TeamState input;
  const PlanKey key = key_now(world, input);
  return reuse(world, key, input, c) == Reuse::kKept;
}

TargetSelector::Reuse TargetSelector::reuse(const WorldModel& world, const PlanKey& key, const TeamState& input,
                                            TargetChoice& c) {
  if (!kept_) {
    replan_reason_ = "no plan yet";
    return Reuse::kReplan;
  }
  if (settings_.keep.max_age > 0 && world.now() - kept_at_ >= settings_.keep.max_age) {
    replan_reason_ = "the plan is " + std::to_string(world.now() - kept_at_) + " cycles old";
    return Reuse::kReplan;
  }
  replan_reason_ = plan_change(kept_key_, key, kept_first_, *graph_, settings_.keep);
  if (!replan_reason_.empty()) {
    const int every = std::max(1, settings_.keep.interval);
    const bool turn = (world.now() + settings_.keep.phase) % every == 0;
    if (every == 1 || turn) return Reuse::kReplan;
    if (concerns_self(kept_key_, key, world.self(), kept_first_)) return Reuse::kOwnChangeBetweenTurns;
    log_->debug("fb {} c{}: {}: waiting for the planning interval ({} cycles)", world.self(), world.now(),
                replan_reason_, every);
    replan_reason_.clear();
  }
  planner_->refresh(world, world.active_brigades(), input.state, *kept_);
  take(world, *kept_, kept_targets_, c);  // refresh() changes no target: the same targets serve
  c.status = "reused";
  c.plan_ms = 0;
  c.warning.clear();
  ++reused_plans_;
  log_->debug("fb {} c{}: team plan of c{} kept (nothing that matters changed)", world.self(), world.now(),
              kept_at_);
  return Reuse::kKept;
}

bool TargetSelector::plan_own(const WorldModel& world, CycleBudget& budget, TargetChoice& c,
                              const AssignmentMessage* defer_to) {
  const bool keeping = settings_.keep.enabled && graph_ != nullptr;
  PlanKey key;
  TeamState input;
  if (keeping) {
    key = key_now(world, input);
    const Reuse kept = reuse(world, key, input, c);
    if (kept == Reuse::kKept) return false;
    if (defer_to != nullptr && kept == Reuse::kOwnChangeBetweenTurns && assigns_burning(world, *defer_to)) {
      // Between its turns: the station's plan has it covered until the brigade's next own plan.
      follow(world, *defer_to, c);
      ++deferred_cycles_;
      log_->debug("fb {} c{}: {}: the station's assignment serves until its turn", world.self(), world.now(),
                  replan_reason_);
      return true;
    }
  }
  // The state the key was taken from is the planner's input (the world has not changed since).
  TeamPlan p = keeping ? planner_->plan(world, input, budget.next(world.now()))
                       : planner_->plan(world, world.active_brigades(), budget.next(world.now()));
  ++planner_calls_;
  take(world, p, nullptr, c);
  if (!keeping) return false;
  c.replan = replan_reason_;
  log_->debug("fb {} c{}: planning again: {}", world.self(), world.now(), replan_reason_);
  kept_first_.clear();
  for (const auto& [fb, list] : p.targets) kept_first_[fb] = list.empty() ? 0 : list.front();
  kept_ = std::move(p);
  kept_targets_ = c.targets;
  kept_key_ = std::move(key);
  kept_at_ = world.now();
  return false;
}

bool TargetSelector::follow(const WorldModel& world, const AssignmentMessage& a, TargetChoice& c) {
  const Assignment* mine = assignment_of(a, world.self());
  if (mine == nullptr) return false;
  c.searchers.clear();
  c.own_step.reset();
  c.held.clear();
  c.target = mine->target;
  // The station's picture is older than ours: drop a target we have since seen out.
  const BuildingKnowledge* k = c.target != 0 ? world.building(c.target) : nullptr;
  if (k != nullptr && !k->burning() && k->observed_at > a.time) c.target = 0;
  for (const auto& x : a.assignments) {
    if (x.target == 0) c.searchers.push_back(x.brigade);
  }
  c.targets = targets_of(a);
  c.mode = "assigned";
  ++assigned_cycles_;
  return true;
}

bool TargetSelector::assigns_burning(const WorldModel& world, const AssignmentMessage& a) const {
  const Assignment* mine = assignment_of(a, world.self());
  if (mine == nullptr || mine->target == 0) return false;
  const BuildingKnowledge* k = world.building(mine->target);
  return k != nullptr && k->burning();
}

bool TargetSelector::keep_last(const WorldModel& world, TargetChoice& c) const {
  // The cycle's planning budget is spent: keep the last target while it still burns (a late plan is never
  // worth a missed cycle).
  if (last_target_ == 0) return false;
  const BuildingKnowledge* k = world.building(last_target_);
  if (k == nullptr || !k->burning()) return false;
  c.target = last_target_;
  c.own_step.reset();
  c.mode = "kept (budget spent)";
  c.status = "skipped";
  return true;
}

TargetChoice TargetSelector::select(const WorldModel& world, const std::optional<AssignmentMessage>& heard,
                                    CycleBudget& budget) {
  const int t = world.now();
  TargetChoice c;
  bool planned = false;
  bool own_done = false;
  const bool keeping = settings_.keep.enabled && graph_ != nullptr;
  const bool fresh = settings_.centre && heard && t - heard->time <= settings_.assignment_timeout;
  if (settings_.centre && settings_.own_plan_first) {
    bool deferred = false;
    if (!budget.exhausted(t)) {
      const AssignmentMessage* defer_to = settings_.station_between_turns && fresh ? &*heard : nullptr;
      deferred = plan_own(world, budget, c, defer_to);
      own_done = true;
    } else if (keeping) {
      own_done = reuse_now(world, c);  // a kept plan costs no planning
    }
    if (deferred) {
      planned = true;  // follow() named the mode
    } else if (own_done) {
      c.mode = "own plan (centre)";
      planned = c.target != 0;
    }
  }
  if (!planned && fresh) {
    // Without follow_known, a fire the brigade knows burning was weighed by its own plan: not followed.
    const bool weighed = own_done && !settings_.follow_known && assigns_burning(world, *heard);
    if (!weighed) planned = follow(world, *heard, c);
  }
  bool reused_late = false;
  if (!planned && !own_done && budget.exhausted(t) && keeping) {
    // Spent, but the last own plan still fits: keep it (it costs no planning).
    reused_late = own_done = reuse_now(world, c);
  }
  if (!planned && !reused_late) planned = budget.exhausted(t) && keep_last(world, c);
  if (!planned && !own_done && budget.exhausted(t)) {
    // Spent, and nothing to keep: no plan this cycle (even a fallback plan costs hundreds of ms at Sakae's
    // size); the brigade searches, and plans again next cycle.
    c.mode = "skipped (budget spent)";
    c.status = "skipped";
    planned = true;
  }
  if (!planned) {
    // No fire from the own plan and no fresh assignment (centre), or decentralised: the own plan decides.
    if (!own_done) plan_own(world, budget, c);
    c.mode = settings_.centre ? "fallback" : "decentralised";
    if (settings_.centre) ++fallback_cycles_;
  }
  last_target_ = c.target;
  return c;
}

}  // namespace rcrs::agent
