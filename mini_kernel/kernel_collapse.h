#pragma once
/// @file The real kernel's earthquake at step 1, as its collapse and misc simulators play it (rcrs-server
/// collapse/ and misc/, with their stock collapse.cfg and misc.cfg values): every building draws a collapse
/// degree by its building code (none, slight, moderate, severe, destroyed) and a Gaussian brokenness for it
/// from the collapse simulator's random generator, building after building in its set's order; every human
/// standing in a building that broke (not a refuge) is then buried with the buildings's buriedness by the
/// misc simulator's per-human draw (wood: always; steel and concrete: 0.8 %). A buried agent cannot act.
/// The mini kernel draws the same sequences (each simulator's Mersenne Twister seeded from random.seed),
/// so it buries the agents the real kernel buries. Blockades, damage and HP loss are not played.

#include <cstdint>
#include <vector>

#include "rcrs_protocol/entity.h"

namespace rcrs::kernel {

class KernelConfig;

/// What the earthquake did.
struct EarthquakeResult {
  int broken_buildings = 0;      ///< Buildings given a brokenness above 0.
  std::vector<EntityId> buried;  ///< Humans buried, ascending.
};

/// Sets every building's BROKENNESS and buries the humans standing in broken buildings (BURIEDNESS), when
/// `kernel-collapse.earthquake` is true (default true). Reads `collapse.<wood|steel|concrete>.p-<degree>`,
/// `collapse.<degree>.mean/.sd` and `misc.buriedness.<code>.<none|partial|half|all>.rate/.value` (defaults:
/// rcrs-server's). Throws std::runtime_error naming the key when a probability is outside 0..1.
EarthquakeResult apply_earthquake(EntityTable& world, const KernelConfig& config);

}  // namespace rcrs::kernel
