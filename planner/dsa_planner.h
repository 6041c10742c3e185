#pragma once
/// @file DSA, the Distributed Stochastic Algorithm (Fitzpatrick & Meertens 2003; variants after Zhang et al.
/// 2005) over the shared DCOP model (`dcop_model.h`), run synchronously in one process.
///
/// Every iteration each brigade computes its best alternative value given the others' current values (the
/// counts of the previous iteration) and, if the variant allows it, takes it with probability `activation`:
///  - A: only when it strictly improves G;
///  - B: when it strictly improves G, or keeps G and the brigade's fire is mis-assigned (F_f(n_f) < 0);
///  - C: whenever it does not lower G (moves between equal values too).
/// Starts from the dcop_greedy assignment; keeps the best assignment seen (anytime). `iterations` rounds, or
/// with `run_to_deadline` until the deadline (at most 100 x iterations when there is none).
///
/// `dsa_distributed` is DSA as the brigades would run it over the radio: one round per step, each brigade
/// deciding its own value from the values its teammates last said (State::agent_commitment), carried over
/// from step to step. Every brigade computes the same round on what it knows and keeps its own entry.

#include <cstdint>
#include <random>
#include <vector>

#include "planner/dcop_model.h"

namespace rcrs::planner {

/// DSA's move rule.
enum class DsaVariant : std::uint8_t { kA = 0, kB = 1, kC = 2 };

/// DSA's settings.
struct DsaOptions {
  DsaVariant variant = DsaVariant::kB;  ///< Move rule.
  double activation = 0.5;              ///< Probability that a brigade allowed to move does.
  int iterations = 50;                  ///< Rounds (see run_to_deadline).
  bool run_to_deadline = false;         ///< Iterate until the deadline instead.
  std::uint64_t seed = 1;               ///< Seed of the activation coins.
};

/// True when the variant lets a brigade whose best alternative changes G by `gain` move (before the coin);
/// `in_conflict`: its current fire is over- or under-assigned. |gain| <= 1e-12 counts as 0.
bool dsa_wants_move(DsaVariant variant, double gain, bool in_conflict);

/// One synchronous round from x: every brigade decides on the same x; coins from `rng`, one per brigade.
std::vector<int> dsa_round(const DcopModel& model, const DsaOptions& options, std::mt19937_64& rng,
                           const std::vector<int>& x);

/// The slots to start a distributed round from: an agent's committed fire where it is in its domain, else its
/// slot in `fallback` (slot per model agent).
std::vector<int> committed_slots(const DcopModel& model, const State& state,
                                 const std::vector<int>& fallback);

/// One distributed DSA round from x: agent a moves as dsa_round would, its coin drawn from (seed, a's state
/// index, a's vertex, steps_left, fires), so that it is the same whichever teammate computes it and differs
/// from step to step as the agent moves and the clock runs.
std::vector<int> distributed_dsa_round(const DcopModel& model, const DsaOptions& options, const State& state,
                                       const std::vector<int>& x);

/// Runs DSA from `start` (slot per model agent); returns the best assignment seen.
DcopResult dsa_solve(const DcopModel& model, const DsaOptions& options, const Deadline& deadline,
                     std::vector<int> start);

/// "dsa".
class DsaPlanner final : public DcopPlanner {
 public:
  /// Declares the DCOP parameters and variant, activation, iterations, run_to_deadline.
  explicit DsaPlanner(std::shared_ptr<const World> world);

 protected:
  DcopResult allocate(const DcopModel& model, const State& state, const Deadline& deadline) override;
};

/// "dsa_distributed": one DSA round per step from the values the agents last said (agent_commitment); an
/// agent that said none starts from its dcop_greedy value. Not anytime: the round's assignment is the plan.
class DistributedDsaPlanner final : public DcopPlanner {
 public:
  /// Declares the DCOP parameters and variant, activation.
  explicit DistributedDsaPlanner(std::shared_ptr<const World> world);
  /// The round starts from the agents' commitments.
  bool reads_commitments() const override { return true; }

 protected:
  DcopResult allocate(const DcopModel& model, const State& state, const Deadline& deadline) override;
};

}  // namespace rcrs::planner
