#pragma once
/// @file The real kernel's GIS draws of floors and building codes (rcrs-server gis2,
/// `gis.map.floor-placement.random` and `gis.map.building-code-placement.random`): when a map's config turns
/// them on, the GIS replaces every building's GML floors and material by draws from the kernel config's random
/// generator (uncommons-maths' Mersenne Twister seeded from `random.seed` read as hexadecimal), one building
/// after another in its building set's order. The mini kernel makes the same draws, so its buildings are the
/// real kernel's without a real game to read them from.

#include <cstdint>
#include <optional>
#include <vector>

#include "mini_kernel/java_random.h"
#include "rcrs_protocol/entity.h"

namespace rcrs::kernel {

class KernelConfig;

/// Applies the GIS's random floors and building codes to every Building-family entity of `world` when the
/// config turns them on (`gis.map.floor-placement.random`, `gis.map.building-code-placement.random`, with
/// `gis.map.max-floor`, `…floor-rate.N`, `gis.map.max-building-code`, `…code-rate.N` and `random.seed`);
/// total area becomes ground area × floors. Returns how many buildings were drawn (0 when both are off).
/// `file_order` lists the buildings as the GML does (the GIS's HashMap keeps that order within a bucket);
/// buildings of `world` missing from it come last, by id. Throws std::runtime_error naming the key when a
/// rate is missing or the rates sum to 0.
int apply_gis_placement(EntityTable& world, const KernelConfig& config,
                        const std::vector<EntityId>& file_order);

/// The humans a scenario created, by kind, each list in scenario order (the order the GIS creates them).
struct ScenarioHumans {
  std::vector<EntityId> fire_brigades, police_forces, ambulance_teams, civilians;
};

/// The GIS's draws of a game: its random floors and building codes (apply_gis_placement), then, from the same
/// generator, each scenario human's id (`senario.human.random-id`, default true as in rcrs-server:
/// nextInt(2^31 - 1), drawn again while taken), fire brigades first, then police, ambulances and civilians.
/// Renumbers the humans of `world` and the lists of `humans` in place. Returns the number of buildings drawn.
/// `kernel_random`, when given, receives the generator after these draws: the real kernel's radio noise
/// draws from it next.
int apply_gis(EntityTable& world, const KernelConfig& config, const std::vector<EntityId>& file_order,
              ScenarioHumans& humans, std::optional<JavaMersenneTwister>* kernel_random = nullptr);

}  // namespace rcrs::kernel
