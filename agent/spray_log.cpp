#include "agent/spray_log.h"

namespace rcrs::agent {

void SprayLog::note(EntityId brigade, int cycle, Spray spray) {
  if (spray.building == 0 || spray.water <= 0) return;
  sprays_[{cycle, brigade}] = spray;
}

double SprayLog::water(EntityId building, int from, int to) const {
  double sum = 0;
  for (auto it = sprays_.lower_bound({from, 0}); it != sprays_.end() && it->first.first < to; ++it) {
    if (it->second.building == building) sum += it->second.water;
  }
  return sum;
}

std::optional<Spray> SprayLog::of(EntityId brigade, int cycle) const {
  const auto it = sprays_.find({cycle, brigade});
  if (it == sprays_.end()) return std::nullopt;
  return it->second;
}

void SprayLog::forget_before(int cycle) { sprays_.erase(sprays_.begin(), sprays_.lower_bound({cycle, 0})); }

}  // namespace rcrs::agent
