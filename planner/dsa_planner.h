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

/// Runs DSA from `start` (slot per model agent); returns the best assignment seen.
DcopResult dsa_solve(const DcopModel& model, const DsaOptions& options, const Deadline& deadline,
                     std::vector<int> start);

/// "dsa".
class DsaPlanner final : public DcopPlanner {
 public:
  /// Declares the DCOP parameters and variant, activation, iterations, run_to_deadline.
  explicit DsaPlanner(std::shared_ptr<const World> world);

 protected:
  DcopResult allocate(const DcopModel& model, const Deadline& deadline) override;
};

}  // namespace rcrs::planner
