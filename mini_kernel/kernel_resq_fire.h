#pragma once
/// @file resq-fire's physics in the mini kernel (`fire-model.kind: resq`): the model the real kernel's fire
/// simulator publishes (rcrs-server's resq-fire, with its `resq-fire.*` parameters), written for this project.
/// Each building holds energy, fuel and a water store; its temperature is energy over heat capacity (volume ×
/// the material's capacity). A cycle: water cools, burning buildings burn fuel at a Gaussian-drawn rate,
/// water cools, the air grid (5 m cells) diffuses and loses heat, each building exchanges heat with the air
/// cells it covers, radiates (T + 293)^4 × wall area × coefficient × σ, a share of it onto the buildings its
/// walls' rays reach, and water cools again. The rays come from resq-fire's own cache file for the map when
/// one is given (`fire-model.rays-dir`), otherwise they are sampled as resq-fire samples them, with a
/// java.util.Random of the game's seed, so the mini kernel plays the real kernel's fire of the same map.

#include <spdlog/logger.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "mini_kernel/java_random.h"
#include "mini_kernel/kernel_fire_model.h"
#include "rcrs_protocol/entity.h"

namespace rcrs::kernel {

class KernelConfig;

/// resq-fire's parameters, read from the same keys as rcrs-server's resq-fire.cfg (defaults: that file).
struct ResqFireParams {
  int cell_size = 5000;                   ///< resq-fire.cell_size, mm: the air grid's cell.
  float air_to_building_flow = 0.0015f;   ///< resq-fire.air_to_building_flow.
  float air_to_air_flow = 1.0f;           ///< resq-fire.air_to_air_flow.
  float energy_loss = 0.86f;              ///< resq-fire.energy_loss: the air keeps this share per cycle.
  float air_cell_heat_capacity = 0.004f;  ///< resq-fire.air_cell_heat_capacity.
  float radiation_coefficient = 0.011f;   ///< resq-fire.radiation_coefficient.
  float water_thermal_capacity = 20.0f;   ///< resq-fire.water_thermal_capacity: energy per unit of water.
  float gamma = 0.2f;                     ///< resq-fire.gamma: water's share on a building not burning.
  std::array<float, 3> capacity{1.1f, 1.0f, 1.5f};       ///< wooden/steel/concrete_capacity, per m³.
  std::array<float, 3> energy{2400.0f, 800.0f, 350.0f};  ///< wooden/steel/concrete_energy: fuel per m³.
  std::array<float, 3> ignition{47.0f, 47.0f, 47.0f};    ///< wooden/steel/concrete_ignition, degrees.
  double burn_rate_average = 0.15;                       ///< resq-fire.burn-rate-average.
  double burn_rate_deviation = 0.02;       ///< resq-fire.burn-rate-variance (used as a standard deviation).
  float ray_rate = 0.0025f;                ///< resq-fire.ray_rate: rays per mm of wall.
  int max_ray_distance = 200000;           ///< resq-fire.max_ray_distance, mm.
  bool refuge_inflammable = false;         ///< resq-fire.refuge_inflammable.
  bool fire_station_inflammable = false;   ///< resq-fire.firestation_inflammable.
  bool police_office_inflammable = false;  ///< resq-fire.policeoffice_inflammable.
  bool ambulance_centre_inflammable = false;  ///< resq-fire.ambulancecenter_inflammable.
  std::string rays_dir;                       ///< fire-model.rays-dir: resq-fire's ray cache ("" = sample).

  /// Reads the keys above; absent keys keep the defaults.
  static ResqFireParams from_config(const KernelConfig& config);
};

/// resq-fire's model over the buildings of a world; deterministic for a seed (random.seed).
class ResqFireModel final : public FireSimulation {
 public:
  /// Builds every building-family entity's state (ground area, floors, building code, outline) and the
  /// rays: from `<rays_dir>/<hash>.rays` when it matches this map, sampled otherwise. Throws
  /// std::runtime_error naming the building when a building has no outline.
  ResqFireModel(const EntityTable& world, ResqFireParams params, std::int64_t seed,
                std::shared_ptr<spdlog::logger> logger = nullptr);

  bool ignite(EntityId id) override;
  bool add_water(EntityId id, double water) override;
  void step() override;
  const BuildingFire* find(EntityId id) const override;
  const std::vector<BuildingFire>& buildings() const override { return buildings_; }
  std::string_view kind() const override { return "resq"; }

  /// resq-fire's map hash (the sum of every building's apex coordinates): its ray cache's file name.
  std::int64_t map_hash() const { return hash_; }
  /// True when the rays came from the cache file, false when sampled here.
  bool rays_from_cache() const { return rays_from_cache_; }
  /// The share of building `from`'s radiation that reaches `to` (0 when none, or not buildings).
  double connection(EntityId from, EntityId to) const;
  /// Air temperature of the cell holding the point (mm), 0 outside the grid.
  double air_temperature(double x, double y) const;

 private:
  struct Cell {
    int x, y;
    double cover;  // share of the cell inside the building
  };
  struct Wall {
    int x1, y1, x2, y2;
    double length;  // mm
    std::size_t owner;
  };
  double temperature(std::size_t i) const { return energy_[i] / capacity_[i]; }
  std::int32_t fieryness(std::size_t i) const;
  void cool(std::size_t i);
  void load_or_sample_rays(std::int64_t seed);
  bool load_rays(const std::filesystem::path& file);
  void sample_rays(std::int64_t seed);
  void publish();

  ResqFireParams params_;
  std::shared_ptr<spdlog::logger> log_;
  std::vector<BuildingFire> buildings_;  // ascending id
  std::unordered_map<EntityId, std::size_t> index_;
  std::vector<std::size_t> order_;  // resq-fire's iteration order over its building set
  std::vector<float> capacity_, fuel_, initial_fuel_;
  std::vector<double> energy_;
  std::vector<std::int32_t> water_;
  std::vector<bool> inflammable_, watered_;
  std::vector<int> material_;      // 0 wood, 1 steel, 2 concrete
  std::vector<double> wall_area_;  // m²
  std::vector<std::vector<Wall>> walls_;
  std::vector<std::vector<Cell>> cells_;
  std::vector<std::vector<std::pair<std::size_t, float>>> connected_;
  std::vector<JavaRandom> burn_rate_;
  std::vector<double> air_, air_next_;
  int min_x_ = 0, min_y_ = 0, nx_ = 1, ny_ = 1;
  std::int64_t hash_ = 0;
  bool rays_from_cache_ = false;
};

/// The fire model `fire-model.kind` names ("resq", the default, or "outline"), built over `world` for the
/// game's seed. Throws std::runtime_error naming the key for any other kind.
std::unique_ptr<FireSimulation> make_fire_simulation(const EntityTable& world, const KernelConfig& config,
                                                     std::uint64_t seed,
                                                     std::shared_ptr<spdlog::logger> logger = nullptr);

}  // namespace rcrs::kernel
