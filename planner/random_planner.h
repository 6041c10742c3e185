#pragma once
/// @file Random (paper Table 1): every agent stays or moves to a uniformly random neighbour. No targets.

#include <memory>
#include <random>

#include "planner/planner.h"

namespace rcrs::planner {

/// The Random baseline "random" (deterministic for its `seed` and the call sequence).
class RandomPlanner final : public Planner {
 public:
  /// The shared parameters only (seed).
  explicit RandomPlanner(std::shared_ptr<const World> world);

 protected:
  Plan solve(const State& state, const Deadline& deadline) override;

 private:
  std::mt19937_64 rng_;
  std::uint64_t seeded_version_ = ~std::uint64_t{0};
};

}  // namespace rcrs::planner
