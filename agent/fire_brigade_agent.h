#pragma once
/// @file A fire brigade (architecture.md, "The per-cycle path of one brigade"): with its sense and the radio
/// reports already in its world model (the base folds them in), it picks its target (TargetSelector: its own
/// plan first in centre mode, the station's newest assignment, the last target when the budget is spent, its
/// own plan for the team otherwise), executes it (extinguish / approach / refill / search) and reports what
/// it sees on radio within its share of the bandwidth.

#include <memory>
#include <optional>

#include "agent/base_agent.h"
#include "agent/fire_executor.h"
#include "agent/search_planner.h"
#include "agent/target_selector.h"

namespace rcrs::agent {

/// The fire brigade agent.
class FireBrigadeAgent : public RoleAgent<kBrigadeRole> {
 public:
  using RoleAgent::RoleAgent;

  /// True when this brigade follows a station's assignments (centre mode with a station on the map).
  bool centre_mode() const { return centre_; }
  /// Cycles in which the brigade planned for itself although in centre mode.
  int fallback_cycles() const { return selector_ ? selector_->fallback_cycles() : 0; }
  /// Cycles in which it followed an assignment.
  int assigned_cycles() const { return selector_ ? selector_->assigned_cycles() : 0; }

 protected:
  void handle_start(const KAConnectOK& ok) override;
  Message decide() override;
  std::vector<Message> communicate() override;

 private:
  FireAction pursue(TargetChoice choice);  // its targets move into the decision record
  /// This brigade's place among the team's brigades as every agent knows them (ascending ids; the team grows
  /// when a brigade is first seen in a sense, so it is read when needed).
  std::size_t place_in_team() const;
  /// True when this brigade stands inside a blockade and nothing it believes burning is within the kernel's
  /// extinguish range of it: it can do nothing for the team until that changes.
  bool out_of_play() const;

  std::unique_ptr<FireExecutor> executor_;
  std::optional<TargetSelector> selector_;
  SearchPlanner search_;
  bool centre_ = false;
};

}  // namespace rcrs::agent
