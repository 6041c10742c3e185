#pragma once
/// @file Binary Max-Sum (Pujol-Gonzalez, Cerquides, Farinelli, Meseguer & Rodriguez-Aguilar 2015, after
/// Tarlow, Givoni & Zemel 2010's cardinality potentials) over the shared DCOP model (`dcop_model.h`).
///
/// One binary variable x_{i,f} per brigade i and fire f of i's domain, with the unary u_i(f). Two kinds of
/// factors: per brigade the one-fire-per-agent constraint sum_f x_{i,f} = 1, and per fire the cardinality
/// potential F_f(sum_i x_{i,f}). Messages are scalars (value of 1 minus value of 0): the agent factor's are
/// -max over the brigade's other fires (top two, O(K)); the fire factor's come from one sort of the incoming
/// differences (`cardinality_messages`, O(n log n) per factor). Damping as in `max_sum`; value selection
/// x_i = argmax_f u_i(f) + r_{f->x_{i,f}}; the best assignment seen is kept (anytime, from dcop_greedy's).

#include "planner/dcop_model.h"
#include "planner/max_sum_planner.h"

namespace rcrs::planner {

/// Runs binary Max-Sum; returns the best assignment seen.
DcopResult binary_max_sum_solve(const DcopModel& model, const MaxSumOptions& options,
                                const Deadline& deadline);

/// "binary_max_sum".
class BinaryMaxSumPlanner final : public MaxSumFamilyPlanner {
 public:
  explicit BinaryMaxSumPlanner(std::shared_ptr<const World> world);
};

}  // namespace rcrs::planner
