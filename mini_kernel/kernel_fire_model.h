#pragma once
/// @file The mini kernel's own fire model (not resq-fire): per-building energy, fuel and a water store, heat
/// radiated to buildings within a footprint gap, fieryness from the fuel fraction (rcrs-protocol.md §8).
/// Calibrated on ../shared/calibration (see README "mini kernel"), the spread re-fitted with
/// scripts/fire-calibrate to resq-fire's do-nothing games on table2-301..310; deterministic for a seed.

#include <cstdint>
#include <optional>
#include <random>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "rcrs_protocol/entity.h"

namespace rcrs::kernel {

class KernelConfig;

/// Fire model parameters; `from_config` reads the `fire-model.*` keys (config/fire-model.cfg).
struct FireParams {
  double ignition_temperature = 47.0;  ///< A flammable building with fuel burns at or above this.
  double ignite_temperature = 100.0;   ///< Temperature given to a scenario ignition.
  double burn_coefficient = 1.2e-4;  ///< Fuel burnt per step = coeff × material factor × fuel × temperature.
  double burn_factor_wood = 1.0;     ///< Material factor, building code 0.
  double burn_factor_steel = 2.0;    ///< Material factor, building code 1.
  double burn_factor_concrete = 3.0;  ///< Material factor, building code 2.
  double burn_floor = 0.0058;       ///< Minimum fuel burnt per step while burning, fraction of initial fuel.
  double burn_variance = 0.05;      ///< Seeded multiplicative jitter of the burn, uniform ±variance.
  double loss_base = 0.029;         ///< Energy lost to the air per step: E × (base + per_degree × T).
  double loss_per_degree = 2.0e-4;  ///< See loss_base.
  double radiation_coefficient = 4.8;         ///< Radiated power = coeff × total area × (T / 100)^exponent.
  double radiation_exponent = 2.0;            ///< See radiation_coefficient.
  double radiation_gap_scale = 1.5;           ///< Metres; received = power / (1 + (gap / scale_i)^2).
  double radiation_gap_area_exponent = 0.29;  ///< scale_i = gap_scale × (total area_i / 100)^this.
  double radiation_max_gap = 13.0;            ///< Metres; no heat crosses a larger footprint gap.
  double water_energy = 20.0;      ///< Energy removed per unit of water (resq-fire water_thermal_capacity).
  double water_gamma = 0.2;        ///< Water efficiency on a building that is not burning.
  double volume_per_area = 3.0;    ///< Volume (m³) per m² of total area.
  double capacity_wood = 1.1;      ///< Heat capacity per m³, wood.
  double capacity_steel = 1.0;     ///< Heat capacity per m³, steel.
  double capacity_concrete = 1.5;  ///< Heat capacity per m³, concrete.
  double fuel_wood = 2400.0;       ///< Fuel per m³, wood.
  double fuel_steel = 800.0;       ///< Fuel per m³, steel.
  double fuel_concrete = 350.0;    ///< Fuel per m³, concrete.
  double random_ignition_p = 0.0;  ///< Per flammable unburnt building and step, seeded.

  /// Reads `fire-model.<name>` keys (names as the members with '_' → '-'); absent keys keep the default.
  static FireParams from_config(const KernelConfig& config);
  bool operator==(const FireParams&) const = default;
};

/// The fire state of one building.
struct BuildingFire {
  EntityId id = 0;             ///< Building entity id.
  std::int32_t urn = 0;        ///< Entity type.
  bool flammable = true;       ///< Refuges, fire stations, police offices, ambulance centres never burn.
  double x = 0, y = 0;         ///< Centroid, mm.
  double total_area = 0;       ///< m².
  double capacity = 1;         ///< Heat capacity (energy per degree).
  double initial_fuel = 0;     ///< Fuel at the start.
  double fuel = 0;             ///< Fuel left.
  double energy = 0;           ///< Heat energy; temperature = energy / capacity.
  double water = 0;            ///< Water store (unused water stays).
  bool ever_watered = false;   ///< Ever received water.
  bool ever_burnt = false;     ///< Ever burnt fuel.
  std::int32_t fieryness = 0;  ///< 0..8 (§8), updated after each step.
  /// Temperature in model degrees.
  double temperature() const { return capacity > 0 ? energy / capacity : 0; }
};

/// A fire simulation over the buildings of a world, as the engine drives it: scenario ignitions, accepted
/// water, one step per cycle, and each building's state for the senses and the score. Two models implement
/// it: KernelFireModel (`fire-model.kind: outline`, this project's own) and ResqFireModel (`resq`,
/// resq-fire's physics; kernel_resq_fire.h).
class FireSimulation {
 public:
  virtual ~FireSimulation() = default;
  /// Sets a building burning (scenario fire); false if not a flammable building.
  virtual bool ignite(EntityId id) = 0;
  /// Adds water to a building's store (accepted AKExtinguish); false if not a building.
  virtual bool add_water(EntityId id, double water) = 0;
  /// One cycle of the fire.
  virtual void step() = 0;
  /// The building's state, or nullptr when `id` is not a building.
  virtual const BuildingFire* find(EntityId id) const = 0;
  /// Every building, in ascending id order.
  virtual const std::vector<BuildingFire>& buildings() const = 0;
  /// The model's name: "outline" or "resq".
  virtual std::string_view kind() const = 0;
  /// Number of buildings with fieryness 1..3.
  int burning_count() const;
};

/// The mini kernel's own fire simulation over the buildings of a world.
class KernelFireModel final : public FireSimulation {
 public:
  /// Builds the state of every building-family entity of `world` (area from BUILDING_AREA_TOTAL, material
  /// from BUILDING_CODE, footprint from EDGES) and precomputes the footprint gaps up to radiation_max_gap.
  KernelFireModel(const EntityTable& world, FireParams params, std::uint64_t seed);

  /// Sets a building burning at ignite_temperature (scenario fire); false if not a flammable building.
  bool ignite(EntityId id) override;
  /// Adds water to a building's store (accepted AKExtinguish); false if not a building.
  bool add_water(EntityId id, double water) override;
  /// One step: burn, cool with water, radiate and lose heat to the air, cool again, update fieryness.
  void step() override;

  /// The building's state, or nullptr when `id` is not a building.
  const BuildingFire* find(EntityId id) const override;
  /// Every building, in ascending id order.
  const std::vector<BuildingFire>& buildings() const override { return buildings_; }
  std::string_view kind() const override { return "outline"; }
  /// The footprint gap (m) between two buildings, when within radiation_max_gap.
  std::optional<double> gap(EntityId a, EntityId b) const;
  /// The parameters in use.
  const FireParams& params() const { return params_; }

 private:
  bool burning(const BuildingFire& b) const;
  void cool(BuildingFire& b) const;
  std::int32_t compute_fieryness(const BuildingFire& b) const;

  FireParams params_;
  std::vector<BuildingFire> buildings_;
  std::vector<int> material_;  // building code per building
  std::unordered_map<EntityId, std::size_t> index_;
  std::vector<std::vector<std::pair<std::size_t, double>>> near_;  // (index, gap m)
  std::mt19937_64 rng_;
};

}  // namespace rcrs::kernel
