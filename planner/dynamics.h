#pragma once
/// @file Rescue-SPATAP dynamics exactly as paper.md: moves, fire spread, extinguishing, reward.
///
/// Contract, for one step from state s under joint move a (a[i] = the vertex agent i goes to: a neighbour of
/// its vertex, or the vertex itself): (1) agents move deterministically to a; (2) every building with an
/// agent on it after the move is `no fire`; (3) every other building that burns in s keeps burning (no
/// burn-out in the model); (4) every other flammable building that does not burn in s ignites independently
/// with probability min(1, p * n) where n = the number of buildings burning in s within `d` metres (footprint
/// distance). The step's reward is r(s') = area of `no fire` buildings in s' / area of all buildings.
/// Sampling takes a caller-owned std::mt19937_64 so runs are deterministic for a seed; `distribution`
/// enumerates every outcome exactly (small worlds: throws std::length_error when more than
/// `max_random_buildings` buildings could ignite).

#include <cstdint>
#include <memory>
#include <random>
#include <span>
#include <vector>

#include "planner/state.h"
#include "planner/world.h"

namespace rcrs::planner {

/// The fire model's two numbers (paper: d = 50 m, p = 0.05).
struct FireModel {
  double spread_distance_m = 50.0;   ///< d: a burning building within d metres adds p.
  double spread_probability = 0.05;  ///< p: ignition probability added per burning neighbour.
};

/// One exact outcome of a step: the next fire state and its probability.
struct FireOutcome {
  std::vector<std::uint8_t> burning;  ///< Per vertex, as State::burning.
  double probability = 0;             ///< Probability of this outcome.
};

/// A uniform double in [0,1) from a 64-bit engine (platform-independent, unlike std distributions).
double uniform01(std::mt19937_64& rng);

/// The Rescue-SPATAP transition and reward functions over one world.
class Dynamics {
 public:
  /// Throws std::invalid_argument when d exceeds the world's near radius, or p is outside [0,1].
  Dynamics(std::shared_ptr<const World> world, FireModel model = {});

  /// The world.
  const World& world() const { return *world_; }
  /// The fire model.
  const FireModel& model() const { return model_; }
  /// Reward of a fire state: area of no-fire buildings / area of all buildings (1 when there are none).
  double reward(std::span<const std::uint8_t> burning) const;
  /// Reward of a state (its fire state).
  double reward(const State& s) const { return reward(s.burning); }
  /// Per vertex: probability that it ignites this step given fires `burning` (0 for burning / non-flammable).
  std::vector<double> ignition_probabilities(std::span<const std::uint8_t> burning) const;
  /// True when `to` is `from` or adjacent to it.
  bool valid_move(int from, int to) const;
  /// True when every agent's move is valid (sizes must match).
  bool valid_joint_move(const State& s, std::span<const int> next) const;
  /// Samples the next state (throws std::invalid_argument on an invalid joint move).
  State sample(const State& s, std::span<const int> next, std::mt19937_64& rng) const;
  /// Every next fire state with its probability (probabilities sum to 1).
  std::vector<FireOutcome> distribution(const State& s, std::span<const int> next,
                                        int max_random_buildings = 20) const;
  /// The state after moving to `next` with fire state `burning` (other fields copied from s, steps_left - 1).
  static State successor(const State& s, std::span<const int> next, std::vector<std::uint8_t> burning);

 private:
  std::shared_ptr<const World> world_;
  FireModel model_;
};

}  // namespace rcrs::planner
