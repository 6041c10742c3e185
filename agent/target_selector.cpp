#include "agent/target_selector.h"

#include <algorithm>

namespace rcrs::agent {

std::vector<EntityId> TargetChoice::planned_fires() const {
  std::vector<EntityId> out;
  for (const auto& [fb, list] : targets) out.insert(out.end(), list.begin(), list.end());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void TargetSelector::plan_own(const WorldModel& world, CycleBudget& budget, TargetChoice& c) {
  const TeamPlan p = planner_->plan(world, world.active_brigades(), budget.next(world.now()));
  c.target = p.target_of(world.self());
  c.status = std::string(planner::to_string(p.status));
  c.plan_ms = p.plan_ms;
  c.fires = p.fires;
  for (const auto& [fb, list] : p.targets) {
    c.targets[fb] = list;
    if (list.empty()) c.searchers.push_back(fb);
  }
  if (const auto it = p.steps.find(world.self()); it != p.steps.end()) c.own_step = it->second;
  c.held = p.held;
  if (p.status == planner::PlannerStatus::kInvalidInput) c.warning = p.message;
}

bool TargetSelector::follow(const WorldModel& world, const AssignmentMessage& a, TargetChoice& c) {
  const auto mine = std::find_if(a.assignments.begin(), a.assignments.end(),
                                 [&](const Assignment& x) { return x.brigade == world.self(); });
  if (mine == a.assignments.end()) return false;
  c.targets.clear();
  c.searchers.clear();
  c.own_step.reset();
  c.held.clear();
  c.target = mine->target;
  // The station's picture is older than ours: drop a target we have since seen out.
  const BuildingKnowledge* k = c.target != 0 ? world.building(c.target) : nullptr;
  if (k != nullptr && !k->burning() && k->observed_at > a.time) c.target = 0;
  for (const auto& x : a.assignments) {
    if (x.target == 0) c.searchers.push_back(x.brigade);
    c.targets[x.brigade] = x.target != 0 ? std::vector<EntityId>{x.target} : std::vector<EntityId>{};
  }
  c.mode = "assigned";
  ++assigned_cycles_;
  return true;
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
  if (settings_.centre && settings_.own_plan_first && !budget.exhausted(t)) {
    plan_own(world, budget, c);
    c.mode = "own plan (centre)";
    own_done = true;
    planned = c.target != 0;
  }
  const bool fresh = settings_.centre && heard && t - heard->time <= settings_.assignment_timeout;
  if (!planned && fresh) planned = follow(world, *heard, c);
  if (!planned) planned = budget.exhausted(t) && keep_last(world, c);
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
