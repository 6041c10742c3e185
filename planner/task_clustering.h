#pragma once
/// @file SPATAP-Ext step 1, task clustering (paper §"Hierarchical Planning by Task Clustering").
///
/// Single-link: a burning building closer than `d_c` metres (footprint distance) to a building already in a
/// cluster joins it. Clusters are returned ordered by their smallest member; members ascending. Uses the
/// world's near lists when d_c <= near_radius_m(), else pairwise footprint distances (O(n^2), fine for a few
/// hundred).

#include <span>
#include <vector>

#include "planner/world.h"

namespace rcrs::planner {

/// Groups `tasks` (building vertices) into single-link clusters with threshold `d_c_m` (strictly closer
/// joins).
std::vector<std::vector<int>> cluster_tasks(const World& world, std::span<const int> tasks, double d_c_m);

}  // namespace rcrs::planner
