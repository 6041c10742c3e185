#pragma once
/// @file Max-Sum (Farinelli, Rogers, Petcu & Jennings 2008) over the shared DCOP model (`dcop_model.h`), run
/// synchronously in one process.
///
/// Factor graph: one variable per brigade (its domain of fires, with its utility u_i as a unary factor) and
/// one factor per fire, F_f(n_f), over the brigades whose domain holds f. Messages are vectors over the
/// receiving variable's domain: variable -> factor q_{i->f}(d) = u_i(d) + sum_{g != f} r_{g->i}(d); factor ->
/// variable r_{f->i}(d) = max over the others' values of F_f(n_f) + sum_j q_{j->f}(x_j), computed for every
/// variable by sorting the others (O(n^2 log n) per factor; `binary_max_sum` does it in O(n log n)), then
/// damped: r <- damping r_old + (1 - damping) r_new. Flooding schedule; value selection x_i = argmax_d u_i(d)
/// + sum_f r_{f->i}(d), with seeded 1e-6 perturbations of u breaking ties. On a tree-shaped factor graph it
/// converges to the optimum; on loopy graphs it may not, so it keeps the best assignment seen (starting from
/// dcop_greedy's): anytime.

#include <cstdint>

#include "planner/dcop_model.h"

namespace rcrs::planner {

/// Settings of both Max-Sum variants.
struct MaxSumOptions {
  int iterations = 50;           ///< Message rounds (see run_to_deadline).
  double damping = 0.5;          ///< Weight of the old message, 0 = none.
  bool run_to_deadline = false;  ///< Iterate until the deadline (at most 100 x iterations).
  std::uint64_t seed = 1;        ///< Seed of the tie-breaking perturbations.
};

/// Runs Max-Sum; returns the best assignment seen.
DcopResult max_sum_solve(const DcopModel& model, const MaxSumOptions& options, const Deadline& deadline);

/// Base of "max_sum" and "binary_max_sum": the DCOP parameters and iterations, damping, run_to_deadline;
/// allocates with `solver`.
class MaxSumFamilyPlanner : public DcopPlanner {
 public:
  /// A Max-Sum solver (max_sum_solve or binary_max_sum_solve).
  using Solver = DcopResult (*)(const DcopModel&, const MaxSumOptions&, const Deadline&);
  /// The planner `name`, solving with `solver`; declares the parameters.
  MaxSumFamilyPlanner(std::string name, std::shared_ptr<const World> world, Solver solver);

 protected:
  DcopResult allocate(const DcopModel& model, const State& state, const Deadline& deadline) final;

 private:
  Solver solver_;
};

/// "max_sum".
class MaxSumPlanner final : public MaxSumFamilyPlanner {
 public:
  explicit MaxSumPlanner(std::shared_ptr<const World> world);
};

}  // namespace rcrs::planner
