#include "agent/spray_log.h"

namespace rcrs::agent {

void SprayLog::add(EntityId building, int cycle, int water) {
  const auto [it, fresh] = water_.try_emplace({building, cycle}, 0);
  it->second += water;
  if (it->second == 0) water_.erase(it);
}

void SprayLog::note(EntityId brigade, int cycle, Spray spray) {
  if (spray.building == 0 || spray.water <= 0) return;
  auto& held = sprays_[{cycle, brigade}];
  if (held.building != 0) add(held.building, cycle, -held.water);
  held = spray;
  add(spray.building, cycle, spray.water);
}

double SprayLog::water(EntityId building, int from, int to) const {
  // Integer litres, so the sum is exact whatever the order (the per-building index gives the same value as a
  // walk over every spray of those cycles).
  long sum = 0;
  for (auto it = water_.lower_bound({building, from}); it != water_.end() && it->first.first == building &&
                                                       it->first.second < to;
       ++it) {
    sum += it->second;
  }
  return static_cast<double>(sum);
}

std::optional<Spray> SprayLog::of(EntityId brigade, int cycle) const {
  const auto it = sprays_.find({cycle, brigade});
  if (it == sprays_.end()) return std::nullopt;
  return it->second;
}

void SprayLog::forget_before(int cycle) {
  const auto end = sprays_.lower_bound({cycle, 0});
  for (auto it = sprays_.begin(); it != end; ++it) add(it->second.building, it->first.first, -it->second.water);
  sprays_.erase(sprays_.begin(), end);
}

}  // namespace rcrs::agent
