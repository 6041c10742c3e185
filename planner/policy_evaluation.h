#pragma once
/// @file Exact evaluation of a planner's policy over the full Rescue-SPATAP MMDP (small worlds, no sampling).
///
/// V(s, h) = sum over every fire outcome o of P(o) [r(o) + gamma V(s', h - 1)], where the joint move at s is
/// what `planner.plan(s)` returns (s.steps_left = h, so finite-horizon planners see the remaining horizon).
/// The value is the expected discounted reward over `horizon` steps; divide by the horizon for the paper's
/// average reward per step. The cost is (outcomes per step)^horizon plan() calls: tiny worlds only.

#include "planner/dynamics.h"
#include "planner/planner.h"

namespace rcrs::planner {

/// Expected discounted reward of following `planner` for `horizon` steps from `state`.
double exact_policy_value(const Dynamics& dynamics, Planner& planner, const State& state, int horizon,
                          double gamma = 1.0, int max_random_buildings = 16);

}  // namespace rcrs::planner
