#include "mini_kernel/kernel_fire_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "rcrs_protocol/urn.h"
#include "mini_kernel/kernel_config.h"

namespace rcrs::kernel {
namespace {

struct P2 {
  double x, y;
};

double point_segment(P2 p, P2 a, P2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 == 0 ? 0 : ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy);
}

/// Smallest distance between the outlines of two polygons, mm (0 when they touch).
double polygon_gap(const std::vector<P2>& a, const std::vector<P2>& b) {
  double best = 1e300;
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) {
      best = std::min(best, point_segment(a[i], b[j], b[(j + 1) % b.size()]));
      best = std::min(best, point_segment(b[j], a[i], a[(i + 1) % a.size()]));
    }
  }
  return best;
}

}  // namespace

FireParams FireParams::from_config(const KernelConfig& c) {
  FireParams p;
  auto rd = [&](const char* name, double& v) { v = c.get_double(std::string("fire-model.") + name, v); };
  rd("ignition-temperature", p.ignition_temperature);
  rd("ignite-temperature", p.ignite_temperature);
  rd("burn-coefficient", p.burn_coefficient);
  rd("burn-factor-wood", p.burn_factor_wood);
  rd("burn-factor-steel", p.burn_factor_steel);
  rd("burn-factor-concrete", p.burn_factor_concrete);
  rd("burn-floor", p.burn_floor);
  rd("burn-variance", p.burn_variance);
  rd("loss-base", p.loss_base);
  rd("loss-per-degree", p.loss_per_degree);
  rd("radiation-coefficient", p.radiation_coefficient);
  rd("radiation-exponent", p.radiation_exponent);
  rd("radiation-gap-scale", p.radiation_gap_scale);
  rd("radiation-gap-area-exponent", p.radiation_gap_area_exponent);
  rd("radiation-max-gap", p.radiation_max_gap);
  rd("water-energy", p.water_energy);
  rd("water-gamma", p.water_gamma);
  rd("volume-per-area", p.volume_per_area);
  rd("capacity-wood", p.capacity_wood);
  rd("capacity-steel", p.capacity_steel);
  rd("capacity-concrete", p.capacity_concrete);
  rd("fuel-wood", p.fuel_wood);
  rd("fuel-steel", p.fuel_steel);
  rd("fuel-concrete", p.fuel_concrete);
  rd("random-ignition-p", p.random_ignition_p);
  return p;
}

KernelFireModel::KernelFireModel(const EntityTable& world, FireParams params, std::uint64_t seed)
    : params_(params), rng_(seed) {
  std::vector<EntityId> ids;
  for (const auto& [id, e] : world.entities()) {
    if (urn::is_building_type(e.urn())) ids.push_back(id);
  }
  std::sort(ids.begin(), ids.end());
  std::vector<std::vector<P2>> polys;
  for (EntityId id : ids) {
    const Entity& e = *world.find(id);
    BuildingFire b;
    b.id = id;
    b.urn = e.urn();
    b.flammable = e.urn() == urn::entity::kBuilding || e.urn() == urn::entity::kGasStation;
    b.x = e.x().value_or(0);
    b.y = e.y().value_or(0);
    b.total_area = std::max<std::int32_t>(1, e.total_area().value_or(e.ground_area().value_or(1)));
    int code = std::clamp(e.get_int(urn::prop::kBuildingCode).value_or(0), 0, 2);
    const double volume = b.total_area * params_.volume_per_area;
    const double cap[3] = {params_.capacity_wood, params_.capacity_steel, params_.capacity_concrete};
    const double fuel[3] = {params_.fuel_wood, params_.fuel_steel, params_.fuel_concrete};
    b.capacity = volume * cap[code];
    b.initial_fuel = b.flammable ? volume * fuel[code] : 0;
    b.fuel = b.initial_fuel;
    index_[id] = buildings_.size();
    buildings_.push_back(b);
    material_.push_back(code);
    std::vector<P2> poly;
    for (const Edge& ed : e.edges()) poly.push_back({double(ed.start_x), double(ed.start_y)});
    if (poly.empty()) poly.push_back({b.x, b.y});
    polys.push_back(std::move(poly));
  }
  // Bounding boxes for a cheap prefilter, then exact outline gaps.
  const std::size_t n = buildings_.size();
  std::vector<std::array<double, 4>> box(n);
  for (std::size_t i = 0; i < n; ++i) {
    box[i] = {1e300, 1e300, -1e300, -1e300};
    for (P2 p : polys[i]) {
      box[i][0] = std::min(box[i][0], p.x);
      box[i][1] = std::min(box[i][1], p.y);
      box[i][2] = std::max(box[i][2], p.x);
      box[i][3] = std::max(box[i][3], p.y);
    }
  }
  near_.assign(n, {});
  const double max_gap_mm = params_.radiation_max_gap * 1000.0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const double gx = std::max({0.0, box[j][0] - box[i][2], box[i][0] - box[j][2]});
      const double gy = std::max({0.0, box[j][1] - box[i][3], box[i][1] - box[j][3]});
      if (std::hypot(gx, gy) > max_gap_mm) continue;
      const double g = polygon_gap(polys[i], polys[j]);
      if (g > max_gap_mm) continue;
      near_[i].push_back({j, g / 1000.0});
      near_[j].push_back({i, g / 1000.0});
    }
  }
}

bool KernelFireModel::burning(const BuildingFire& b) const {
  return b.flammable && b.fuel > 0 && b.temperature() >= params_.ignition_temperature;
}

bool KernelFireModel::ignite(EntityId id) {
  auto it = index_.find(id);
  if (it == index_.end()) return false;
  BuildingFire& b = buildings_[it->second];
  if (!b.flammable || b.fuel <= 0) return false;
  b.energy = std::max(b.energy, params_.ignite_temperature * b.capacity);
  b.fieryness = compute_fieryness(b);
  return true;
}

bool KernelFireModel::add_water(EntityId id, double water) {
  auto it = index_.find(id);
  if (it == index_.end()) return false;
  BuildingFire& b = buildings_[it->second];
  if (water > 0) {
    b.water += water;
    b.ever_watered = true;
  }
  return true;
}

void KernelFireModel::cool(BuildingFire& b) const {
  if (b.water <= 0 || b.energy <= 0) return;
  const double per_unit = params_.water_energy * (burning(b) ? 1.0 : params_.water_gamma);
  if (per_unit <= 0) return;
  const double used = std::min(b.water, b.energy / per_unit);
  b.energy = std::max(0.0, b.energy - used * per_unit);
  b.water -= used;
}

std::int32_t KernelFireModel::compute_fieryness(const BuildingFire& b) const {
  if (b.initial_fuel <= 0) return b.ever_watered ? 4 : 0;
  const double frac = b.fuel / b.initial_fuel;
  if (b.fuel <= 1e-9 * b.initial_fuel) return 8;
  if (burning(b)) return frac > 0.66 ? 1 : (frac > 0.33 ? 2 : 3);
  if (b.ever_burnt) return frac > 0.66 ? 5 : (frac > 0.33 ? 6 : 7);
  return b.ever_watered ? 4 : 0;
}

void KernelFireModel::step() {
  const std::size_t n = buildings_.size();
  std::uniform_real_distribution<double> jitter(-params_.burn_variance, params_.burn_variance);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  if (params_.random_ignition_p > 0) {
    for (auto& b : buildings_) {
      if (b.flammable && !burning(b) && b.fuel >= b.initial_fuel && b.initial_fuel > 0 &&
          unit(rng_) < params_.random_ignition_p) {
        b.energy = std::max(b.energy, params_.ignite_temperature * b.capacity);
      }
    }
  }
  // 1. Burn.
  const double factor[3] = {params_.burn_factor_wood, params_.burn_factor_steel,
                            params_.burn_factor_concrete};
  for (std::size_t i = 0; i < n; ++i) {
    BuildingFire& b = buildings_[i];
    if (!burning(b)) continue;
    const double j = params_.burn_variance > 0 ? 1.0 + jitter(rng_) : 1.0;
    double burn = params_.burn_coefficient * factor[material_[i]] * b.fuel * b.temperature() * j;
    burn = std::min(b.fuel, std::max(params_.burn_floor * b.initial_fuel, burn));
    b.fuel -= burn;
    if (b.fuel < 1e-9 * b.initial_fuel) b.fuel = 0;
    b.energy += burn;
    b.ever_burnt = true;
  }
  // 2. Water.
  for (auto& b : buildings_) cool(b);
  // 3. Radiation between buildings and loss to the air.
  std::vector<double> gained(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const BuildingFire& b = buildings_[i];
    if (!burning(b)) continue;
    const double power = params_.radiation_coefficient * b.total_area *
                         std::pow(b.temperature() / 100.0, params_.radiation_exponent);
    const double scale =
        params_.radiation_gap_scale * std::pow(b.total_area / 100.0, params_.radiation_gap_area_exponent);
    for (auto [j, gap] : near_[i]) {
      const double r = gap / scale;
      gained[j] += power / (1.0 + r * r);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    BuildingFire& b = buildings_[i];
    const double loss = std::min(0.9, params_.loss_base + params_.loss_per_degree * b.temperature());
    b.energy = std::max(0.0, b.energy + gained[i] - b.energy * loss);
  }
  // 4. Water again (as resq-fire cools twice), then fieryness.
  for (auto& b : buildings_) {
    cool(b);
    b.fieryness = compute_fieryness(b);
  }
}

const BuildingFire* KernelFireModel::find(EntityId id) const {
  auto it = index_.find(id);
  return it == index_.end() ? nullptr : &buildings_[it->second];
}

int FireSimulation::burning_count() const {
  int n = 0;
  for (const auto& b : buildings()) n += (b.fieryness >= 1 && b.fieryness <= 3) ? 1 : 0;
  return n;
}

std::optional<double> KernelFireModel::gap(EntityId a, EntityId b) const {
  auto ia = index_.find(a);
  auto ib = index_.find(b);
  if (ia == index_.end() || ib == index_.end()) return std::nullopt;
  for (auto [j, g] : near_[ia->second]) {
    if (j == ib->second) return g;
  }
  return std::nullopt;
}

}  // namespace rcrs::kernel
