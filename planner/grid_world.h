#pragma once
/// @file Generated grid worlds (tests, benchmarks, simulator experiments until real maps are wired in).
///
/// Contract: a lattice of road intersections `block_m` apart (optionally subdivided by intermediate road
/// vertices), with up to four square buildings per block, each attached to its nearest intersection.
/// Buildings get random total areas in [area_min_m2, area_max_m2] (their footprints stay squares of
/// `building_side_m`); a fraction `non_flammable_fraction` are refuges (flammable = false). Near buildings
/// are computed for `near_radius_m`. Deterministic for a seed. Vertex order: all roads first, then all
/// buildings.

#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "planner/state.h"
#include "planner/world.h"

namespace rcrs::planner {

/// Parameters of a generated grid world.
struct GridWorldSpec {
  int buildings = 37;                   ///< Number of buildings.
  int buildings_per_block = 4;          ///< 1..4 buildings per block.
  int road_subdivisions = 1;            ///< Intermediate road vertices per lattice edge.
  double block_m = 40.0;                ///< Distance between intersections, m.
  double building_side_m = 14.0;        ///< Footprint side, m.
  double area_min_m2 = 50.0;            ///< Smallest total area, m^2.
  double area_max_m2 = 800.0;           ///< Largest total area, m^2.
  double non_flammable_fraction = 0.0;  ///< Share of refuges.
  double near_radius_m = 50.0;          ///< Radius for World::compute_near_buildings.
  std::uint64_t seed = 1;               ///< Seed for areas and refuges.
};

/// Builds a grid world (throws std::invalid_argument on a bad spec).
World make_grid_world(const GridWorldSpec& spec);

/// A grid world with exactly `total_vertices` vertices: the grid plus dead-end road spurs (throws when the
/// grid alone is larger).
World make_district(int buildings, int total_vertices, std::uint64_t seed, double near_radius_m = 50.0);

/// A random state: `agents` agents on random vertices, `burning` distinct random flammable buildings burning,
/// water needs = 3000 per 200 m^2 of total area (calibration rule of thumb for young fires) when
/// `with_water`.
State make_random_state(const World& world, int agents, int burning, std::uint64_t seed,
                        bool with_water = false);

}  // namespace rcrs::planner
