#include "mini_kernel/kernel_resq_fire.h"

#include <spdlog/sinks/null_sink.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>

#include "mini_kernel/kernel_config.h"
#include "rcrs_protocol/urn.h"

namespace rcrs::kernel {
namespace {

namespace u = rcrs::urn;

constexpr double kStefanBoltzmann = 0.000000056704;
constexpr int kFloorHeight = 3;
constexpr float kWeightGrid = 0.2f;

/// java.awt.Polygon's insideness (crossings, half-open on the lower and left edges).
struct JavaPolygon {
  std::vector<std::int32_t> xs, ys;
  std::int32_t min_x = 0, min_y = 0, max_x = 0, max_y = 0;

  explicit JavaPolygon(const std::vector<std::int32_t>& apexes) {
    for (std::size_t k = 0; k + 1 < apexes.size(); k += 2) {
      xs.push_back(apexes[k]);
      ys.push_back(apexes[k + 1]);
    }
    if (!xs.empty()) {
      min_x = *std::min_element(xs.begin(), xs.end());
      max_x = *std::max_element(xs.begin(), xs.end());
      min_y = *std::min_element(ys.begin(), ys.end());
      max_y = *std::max_element(ys.begin(), ys.end());
    }
  }

  bool contains(double x, double y) const {
    const std::size_t n = xs.size();
    if (n <= 2 || !(x >= min_x && y >= min_y && x < max_x && y < max_y)) return false;
    int hits = 0;
    std::int32_t last_x = xs[n - 1], last_y = ys[n - 1];
    for (std::size_t i = 0; i < n; last_x = xs[i], last_y = ys[i], ++i) {
      const std::int32_t cur_x = xs[i], cur_y = ys[i];
      if (cur_y == last_y) continue;
      std::int32_t left_x;
      if (cur_x < last_x) {
        if (x >= last_x) continue;
        left_x = cur_x;
      } else {
        if (x >= cur_x) continue;
        left_x = last_x;
      }
      double test1, test2;
      if (cur_y < last_y) {
        if (y < cur_y || y >= last_y) continue;
        if (x < left_x) {
          ++hits;
          continue;
        }
        test1 = x - cur_x;
        test2 = y - cur_y;
      } else {
        if (y < last_y || y >= cur_y) continue;
        if (x < left_x) {
          ++hits;
          continue;
        }
        test1 = x - last_x;
        test2 = y - last_y;
      }
      if (test1 < (test2 / (last_y - cur_y) * (last_x - cur_x))) ++hits;
    }
    return (hits & 1) != 0;
  }
};

struct IntPoint {
  std::int32_t x, y;
};

double distance(IntPoint a, IntPoint b) {
  const double dx = double(a.x) - b.x, dy = double(a.y) - b.y;
  return std::sqrt(dx * dx + dy * dy);
}

/// Where segment a-b crosses segment c-d, in single precision as resq-fire computes it; false if not.
bool intersect(IntPoint a, IntPoint b, IntPoint c, IntPoint d, IntPoint& out) {
  const float ax = float(a.x), ay = float(a.y), bx = float(b.x), by = float(b.y);
  const float cx = float(c.x), cy = float(c.y), dx = float(d.x), dy = float(d.y);
  const float dx1 = bx - ax, dy1 = by - ay, dx2 = dx - cx, dy2 = dy - cy;
  const float den = dx1 * dy2 - dx2 * dy1;
  const float s = (dx1 * (ay - cy) - dy1 * (ax - cx)) / den;
  const float t = (dx2 * (ay - cy) - dy2 * (ax - cx)) / den;
  if (s >= 0 && s <= 1 && t >= 0 && t <= 1) {
    out = {static_cast<std::int32_t>(ax + t * dx1), static_cast<std::int32_t>(ay + t * dy1)};
    return true;
  }
  return false;
}

/// A random point on a wall, drawn as resq-fire draws it (the x share first, then the line's y).
IntPoint random_point_on(IntPoint a, IntPoint b, JavaRandom& rnd) {
  const bool vertical = a.x == b.x;
  float m = 0, c = 0;
  if (!vertical) {
    m = (float(a.y) - float(b.y)) / (float(a.x) - float(b.x));
    c = float(a.y) - m * float(a.x);
  }
  float dx = std::max(float(a.x), float(b.x)) - std::min(float(a.x), float(b.x));
  dx = static_cast<float>(dx * rnd.next_double());
  dx += std::min(float(a.x), float(b.x));
  if (vertical) {
    std::int32_t p = std::max(a.y, b.y) - std::min(a.y, b.y);
    p = static_cast<std::int32_t>(p * rnd.next_double());
    return {a.x, p + std::min(a.y, b.y)};
  }
  const float y = m * dx + c;
  return {static_cast<std::int32_t>(dx), static_cast<std::int32_t>(y)};
}

IntPoint random_point_around(IntPoint a, double length, JavaRandom& rnd) {
  const double angle = rnd.next_double() * 2.0 * std::numbers::pi;
  const double x = std::sin(angle) * length;
  const double y = std::cos(angle) * length;
  return {static_cast<std::int32_t>(x) + a.x, static_cast<std::int32_t>(y) + a.y};
}

}  // namespace

ResqFireParams ResqFireParams::from_config(const KernelConfig& c) {
  ResqFireParams p;
  auto f = [&](const char* key, float& v) { v = static_cast<float>(c.get_double(key, v)); };
  auto d = [&](const char* key, double& v) { v = c.get_double(key, v); };
  auto b = [&](const char* key, bool& v) { v = c.get_bool(key, v); };
  p.cell_size = static_cast<int>(c.get_int("resq-fire.cell_size", p.cell_size));
  f("resq-fire.air_to_building_flow", p.air_to_building_flow);
  f("resq-fire.air_to_air_flow", p.air_to_air_flow);
  f("resq-fire.energy_loss", p.energy_loss);
  f("resq-fire.air_cell_heat_capacity", p.air_cell_heat_capacity);
  f("resq-fire.radiation_coefficient", p.radiation_coefficient);
  f("resq-fire.water_thermal_capacity", p.water_thermal_capacity);
  f("resq-fire.gamma", p.gamma);
  const char* materials[3] = {"wooden", "steel", "concrete"};
  for (int m = 0; m < 3; ++m) {
    const std::string base = std::string("resq-fire.") + materials[m];
    p.capacity[m] = static_cast<float>(c.get_double(base + "_capacity", p.capacity[m]));
    p.energy[m] = static_cast<float>(c.get_double(base + "_energy", p.energy[m]));
    p.ignition[m] = static_cast<float>(c.get_double(base + "_ignition", p.ignition[m]));
  }
  d("resq-fire.burn-rate-average", p.burn_rate_average);
  d("resq-fire.burn-rate-variance", p.burn_rate_deviation);
  f("resq-fire.ray_rate", p.ray_rate);
  p.max_ray_distance = static_cast<int>(c.get_int("resq-fire.max_ray_distance", p.max_ray_distance));
  b("resq-fire.refuge_inflammable", p.refuge_inflammable);
  b("resq-fire.firestation_inflammable", p.fire_station_inflammable);
  b("resq-fire.policeoffice_inflammable", p.police_office_inflammable);
  b("resq-fire.ambulancecenter_inflammable", p.ambulance_centre_inflammable);
  p.rays_dir = c.get("fire-model.rays-dir", p.rays_dir);
  if (p.cell_size <= 0) throw std::runtime_error("resq-fire.cell_size must be positive");
  if (p.max_ray_distance <= 0) throw std::runtime_error("resq-fire.max_ray_distance must be positive");
  return p;
}

ResqFireModel::ResqFireModel(const EntityTable& world, ResqFireParams params, std::int64_t seed,
                             std::shared_ptr<spdlog::logger> logger)
    : params_(std::move(params)),
      log_(logger ? std::move(logger)
                  : std::make_shared<spdlog::logger>("resq-fire",
                                                     std::make_shared<spdlog::sinks::null_sink_mt>())) {
  std::vector<EntityId> ids;
  for (const auto& [id, e] : world.entities()) {
    if (u::is_building_type(e.urn())) ids.push_back(id);
  }
  std::sort(ids.begin(), ids.end());
  const std::size_t n = ids.size();
  std::vector<std::vector<std::int32_t>> apexes(n);
  capacity_.resize(n);
  fuel_.resize(n);
  initial_fuel_.resize(n);
  energy_.assign(n, 0.0);
  water_.assign(n, 0);
  inflammable_.assign(n, true);
  watered_.assign(n, false);
  material_.assign(n, 0);
  wall_area_.assign(n, 0.0);
  walls_.resize(n);
  cells_.resize(n);
  connected_.resize(n);
  burn_rate_.assign(n, JavaRandom(seed));
  for (std::size_t i = 0; i < n; ++i) {
    const Entity& e = *world.find(ids[i]);
    BuildingFire b;
    b.id = ids[i];
    b.urn = e.urn();
    switch (e.urn()) {
      case u::entity::kRefuge:
        inflammable_[i] = params_.refuge_inflammable;
        break;
      case u::entity::kFireStation:
        inflammable_[i] = params_.fire_station_inflammable;
        break;
      case u::entity::kPoliceOffice:
        inflammable_[i] = params_.police_office_inflammable;
        break;
      case u::entity::kAmbulanceCentre:
        inflammable_[i] = params_.ambulance_centre_inflammable;
        break;
      default:
        break;
    }
    b.flammable = inflammable_[i];
    b.x = e.x().value_or(0);
    b.y = e.y().value_or(0);
    // Building code 0 wood, 1 steel, any other concrete (as resq-fire reads it).
    const int code = e.get_int(u::prop::kBuildingCode).value_or(0);
    const int m = code == 0 ? 0 : (code == 1 ? 1 : 2);
    material_[i] = m;
    const float ground = static_cast<float>(e.ground_area().value_or(0));
    const int floors = e.get_int(u::prop::kFloors).value_or(1);
    const float volume = ground * static_cast<float>(floors) * static_cast<float>(kFloorHeight);
    initial_fuel_[i] = params_.energy[m] * volume;
    fuel_[i] = initial_fuel_[i];
    capacity_[i] = volume * params_.capacity[m];
    b.total_area = e.total_area().value_or(static_cast<std::int32_t>(ground) * floors);
    b.capacity = capacity_[i];
    b.initial_fuel = initial_fuel_[i];
    b.fuel = fuel_[i];
    if (!(capacity_[i] > 0)) {
      throw std::runtime_error("resq fire model: building " + std::to_string(ids[i]) +
                               " has no volume (ground area " + std::to_string(ground) + " m², floors " +
                               std::to_string(floors) + ")");
    }
    for (const Edge& ed : e.edges()) {
      apexes[i].push_back(ed.start_x);
      apexes[i].push_back(ed.start_y);
    }
    if (apexes[i].size() < 6) {
      throw std::runtime_error("resq fire model: building " + std::to_string(ids[i]) + " has no outline (" +
                               std::to_string(apexes[i].size() / 2) + " apexes)");
    }
    index_[b.id] = i;
    buildings_.push_back(b);
  }
  // resq-fire iterates a HashSet of its buildings, filled from the kernel's entity map: bucket order.
  const std::uint32_t set_cap = java_grown_table(n);
  const std::uint32_t model_cap = java_grown_table(world.entities().size());
  order_.resize(n);
  for (std::size_t i = 0; i < n; ++i) order_[i] = i;
  std::stable_sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) {
    const std::uint32_t sa = java_bucket(ids[a], set_cap), sb = java_bucket(ids[b], set_cap);
    if (sa != sb) return sa < sb;
    return java_bucket(ids[a], model_cap) < java_bucket(ids[b], model_cap);
  });
  // Walls: consecutive apexes, zero-length ones skipped but the closing one; wall area counts all but
  // the closing wall, at one floor's height (as resq-fire counts it).
  std::int32_t min_x = std::numeric_limits<std::int32_t>::max(), min_y = min_x;
  std::int32_t max_x = std::numeric_limits<std::int32_t>::min(), max_y = max_x;
  std::int64_t hash = 0;
  for (std::size_t oi : order_) {
    const auto& ap = apexes[oi];
    for (std::size_t k = 0; k < ap.size(); ++k) {
      if (std::numeric_limits<std::int64_t>::max() - hash <= ap[k]) hash = 0;
      hash += ap[k];
      if (k % 2 == 0) {
        min_x = std::min(min_x, ap[k]);
        max_x = std::max(max_x, ap[k]);
      } else {
        min_y = std::min(min_y, ap[k]);
        max_y = std::max(max_y, ap[k]);
      }
    }
    double area = 0;
    std::int32_t lx = ap[0], ly = ap[1];
    for (std::size_t k = 2; k + 1 < ap.size(); k += 2) {
      const std::int32_t tx = ap[k], ty = ap[k + 1];
      if (!(lx == tx && ly == ty)) {
        const double len = distance({lx, ly}, {tx, ty});
        walls_[oi].push_back({lx, ly, tx, ty, len, oi});
        area += double(kFloorHeight) * 1000.0 * len;
      }
      lx = tx;
      ly = ty;
    }
    walls_[oi].push_back({lx, ly, ap[0], ap[1], distance({lx, ly}, {ap[0], ap[1]}), oi});
    wall_area_[oi] = area / 1000000.0;
  }
  hash_ = hash;
  min_x_ = min_x;
  min_y_ = min_y;
  nx_ = 1 + (max_x - min_x) / params_.cell_size;
  ny_ = 1 + (max_y - min_y) / params_.cell_size;
  air_.assign(static_cast<std::size_t>(nx_) * ny_, 0.0);
  air_next_ = air_;
  // Air cells: the share of 10 × 10 sample points of a cell inside the outline.
  const int cs = params_.cell_size;
  for (std::size_t i = 0; i < n; ++i) {
    const JavaPolygon poly(apexes[i]);
    const int x0 = std::max(0, (poly.min_x - min_x_) / cs - 1),
              x1 = std::min(nx_ - 1, (poly.max_x - min_x_) / cs);
    const int y0 = std::max(0, (poly.min_y - min_y_) / cs - 1),
              y1 = std::min(ny_ - 1, (poly.max_y - min_y_) / cs);
    const double step = static_cast<float>(cs) / 10.0f;
    for (int x = x0; x <= x1; ++x) {
      for (int y = y0; y <= y1; ++y) {
        const double xv = static_cast<float>(x * cs + min_x_), yv = static_cast<float>(y * cs + min_y_);
        int count = 0;
        for (int a = 0; a < 10; ++a) {
          for (int c = 0; c < 10; ++c) count += poly.contains(step * a + xv, step * c + yv) ? 1 : 0;
        }
        if (count > 0) cells_[i].push_back({x, y, count / 100.0});
      }
    }
  }
  load_or_sample_rays(seed);
  publish();
}

void ResqFireModel::load_or_sample_rays(std::int64_t seed) {
  if (!params_.rays_dir.empty()) {
    const std::filesystem::path file =
        std::filesystem::path(params_.rays_dir) / (std::to_string(hash_) + ".rays");
    std::error_code ec;
    if (std::filesystem::exists(file, ec)) {
      if (load_rays(file)) {
        rays_from_cache_ = true;
        log_->info("resq fire model: rays from {}", file.string());
        return;
      }
      log_->warn("resq fire model: {} does not match this map; sampling the rays", file.string());
    } else {
      log_->info("resq fire model: no ray cache {} for this map; sampling the rays", file.string());
    }
  }
  sample_rays(seed);
}

bool ResqFireModel::load_rays(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return false;
  std::map<std::pair<std::int64_t, std::int64_t>, std::size_t> at;
  for (std::size_t i = 0; i < buildings_.size(); ++i) {
    at[{static_cast<std::int64_t>(buildings_[i].x), static_cast<std::int64_t>(buildings_[i].y)}] = i;
  }
  std::vector<std::vector<std::pair<std::size_t, float>>> connected(buildings_.size());
  std::vector<bool> seen(buildings_.size(), false);
  double rate = 0;
  if (!(in >> rate)) return false;
  std::int64_t x, y, quantity;
  while (in >> x >> y >> quantity) {
    auto it = at.find({x, y});
    if (it == at.end() || quantity < 0 || quantity > static_cast<std::int64_t>(buildings_.size()))
      return false;
    auto& list = connected[it->second];
    seen[it->second] = true;
    for (std::int64_t c = 0; c < quantity; ++c) {
      std::int64_t ox, oy;
      float w;
      if (!(in >> ox >> oy >> w)) return false;
      auto other = at.find({ox, oy});
      if (other == at.end() || !(w >= 0 && w <= 1)) return false;
      list.push_back({other->second, w});
    }
  }
  if (!in.eof()) return false;
  if (std::find(seen.begin(), seen.end(), false) != seen.end()) return false;
  connected_ = std::move(connected);
  return true;
}

void ResqFireModel::sample_rays(std::int64_t seed) {
  // Every wall, in resq-fire's order (buildings in set order, each building's walls in outline order).
  std::vector<const Wall*> all;
  for (std::size_t oi : order_) {
    for (const Wall& w : walls_[oi]) all.push_back(&w);
  }
  // A uniform grid over the walls' boxes finds a ray's candidates; the closest hit wins, ties by order.
  const double cell = 20000.0;
  const int gx = std::max(1, 1 + static_cast<int>((nx_ * double(params_.cell_size)) / cell) + 2);
  const int gy = std::max(1, 1 + static_cast<int>((ny_ * double(params_.cell_size)) / cell) + 2);
  const double ox = min_x_ - cell, oy = min_y_ - cell;
  std::vector<std::vector<std::uint32_t>> grid(static_cast<std::size_t>(gx) * gy);
  auto cell_of = [&](double v, double o, int count) {
    return std::clamp(static_cast<int>(std::floor((v - o) / cell)), 0, count - 1);
  };
  for (std::uint32_t k = 0; k < all.size(); ++k) {
    const Wall& w = *all[k];
    const int ax = cell_of(std::min(w.x1, w.x2), ox, gx), bx = cell_of(std::max(w.x1, w.x2), ox, gx);
    const int ay = cell_of(std::min(w.y1, w.y2), oy, gy), by = cell_of(std::max(w.y1, w.y2), oy, gy);
    for (int x = ax; x <= bx; ++x) {
      for (int y = ay; y <= by; ++y) grid[static_cast<std::size_t>(x) * gy + y].push_back(k);
    }
  }
  JavaRandom rnd(seed);
  const double rate = static_cast<double>(params_.ray_rate);
  std::vector<std::uint32_t> stamp(all.size(), 0);
  std::uint32_t ray_id = 0;
  std::vector<std::uint32_t> candidates;
  for (std::size_t oi : order_) {
    std::map<std::size_t, int> hits;
    int total_rays = 0;
    for (const Wall& w : walls_[oi]) {
      const int rays = static_cast<int>(std::ceil(w.length * rate));
      total_rays += rays;
      const IntPoint a{w.x1, w.y1}, b{w.x2, w.y2};
      for (int r = 0; r < rays; ++r) {
        const IntPoint start = random_point_on(a, b, rnd);
        const IntPoint end = random_point_around(start, params_.max_ray_distance, rnd);
        ++ray_id;
        candidates.clear();
        // Walk the grid cells of the ray's box: rays are at most max_ray_distance long.
        const int cx0 = cell_of(std::min(start.x, end.x), ox, gx),
                  cx1 = cell_of(std::max(start.x, end.x), ox, gx);
        const int cy0 = cell_of(std::min(start.y, end.y), oy, gy),
                  cy1 = cell_of(std::max(start.y, end.y), oy, gy);
        for (int x = cx0; x <= cx1; ++x) {
          for (int y = cy0; y <= cy1; ++y) {
            for (std::uint32_t k : grid[static_cast<std::size_t>(x) * gy + y]) {
              if (stamp[k] != ray_id) {
                stamp[k] = ray_id;
                candidates.push_back(k);
              }
            }
          }
        }
        std::sort(candidates.begin(), candidates.end());
        const Wall* closest = nullptr;
        double best = std::numeric_limits<double>::max();
        for (std::uint32_t k : candidates) {
          const Wall* other = all[k];
          if (other == &w) continue;
          IntPoint cross;
          if (intersect(start, end, {other->x1, other->y1}, {other->x2, other->y2}, cross)) {
            const double dist = distance(cross, start);
            if (dist < best) {
              best = dist;
              closest = other;
            }
          }
        }
        if (closest != nullptr && closest->owner != oi) ++hits[closest->owner];
      }
    }
    for (const auto& [other, count] : hits) {
      connected_[oi].push_back({other, static_cast<float>(count) / static_cast<float>(total_rays)});
    }
  }
}

std::int32_t ResqFireModel::fieryness(std::size_t i) const {
  if (!inflammable_[i]) return 0;
  const float fuel = fuel_[i], init = initial_fuel_[i];
  if (temperature(i) >= params_.ignition[material_[i]]) {
    if (fuel >= init * 0.66) return 1;
    if (fuel >= init * 0.33) return 2;
    if (fuel > 0) return 3;
  }
  if (fuel == init) return watered_[i] ? 4 : 0;
  if (fuel >= init * 0.66) return 5;
  if (fuel >= init * 0.33) return 6;
  if (fuel > 0) return 7;
  return 8;
}

bool ResqFireModel::ignite(EntityId id) {
  auto it = index_.find(id);
  if (it == index_.end()) return false;
  const std::size_t i = it->second;
  if (!inflammable_[i] || fuel_[i] <= 0) return false;
  const float ign = params_.ignition[material_[i]];
  energy_[i] = static_cast<double>(capacity_[i] * ign) * 1.5;
  publish();
  return true;
}

bool ResqFireModel::add_water(EntityId id, double water) {
  auto it = index_.find(id);
  if (it == index_.end()) return false;
  const auto w = static_cast<std::int32_t>(water);
  if (w > 0) {
    water_[it->second] += w;
    watered_[it->second] = true;
  }
  return true;
}

void ResqFireModel::cool(std::size_t i) {
  if (water_[i] <= 0) return;
  const int f = fieryness(i);
  const double coefficient =
      f > 0 && f < 4 ? params_.water_thermal_capacity : params_.water_thermal_capacity * params_.gamma;
  const double de = temperature(i) * capacity_[i];
  if (de <= 0) return;
  double effect = water_[i] * coefficient;
  std::int32_t consumed = water_[i];
  if (effect > de) {
    const double pc = 1 - ((effect - de) / effect);
    effect *= pc;
    consumed = static_cast<std::int32_t>(consumed * pc);
  }
  water_[i] -= consumed;
  energy_[i] -= effect;
}

void ResqFireModel::step() {
  const std::size_t n = buildings_.size();
  // Burn.
  for (std::size_t i : order_) {
    if (temperature(i) >= params_.ignition[material_[i]] && fuel_[i] > 0 && inflammable_[i]) {
      float consumed = 0;
      if (fuel_[i] != 0) {
        const auto tf = static_cast<float>(temperature(i) / 1000.0f);
        const float lf = fuel_[i] / initial_fuel_[i];
        const double rate =
            burn_rate_[i].next_gaussian() * params_.burn_rate_deviation + params_.burn_rate_average;
        float f = static_cast<float>(tf * lf * rate);
        if (f < 0.005f) f = 0.005f;
        consumed = initial_fuel_[i] * f;
      }
      if (consumed > fuel_[i]) consumed = fuel_[i];
      energy_[i] += consumed;
      fuel_[i] -= consumed;
    }
  }
  for (std::size_t i : order_) cool(i);
  // The air grid: each cell takes the mean of its eight neighbours (outside: 0) and keeps energy_loss of it.
  const double weight_sum = static_cast<float>(8 * kWeightGrid);
  for (int x = 0; x < nx_; ++x) {
    for (int y = 0; y < ny_; ++y) {
      auto at = [&](int a, int b) {
        return a < 0 || b < 0 || a >= nx_ || b >= ny_ ? 0.0 : air_[static_cast<std::size_t>(a) * ny_ + b];
      };
      double total = at(x + 1, y - 1) + at(x + 1, y) + at(x + 1, y + 1) + at(x, y - 1) + at(x, y + 1) +
                     at(x - 1, y - 1) + at(x - 1, y) + at(x - 1, y + 1);
      total *= kWeightGrid;
      const double cur = air_[static_cast<std::size_t>(x) * ny_ + y];
      const double dt = total / weight_sum - cur;
      const double change = dt * params_.air_to_air_flow * 1.0f;
      air_next_[static_cast<std::size_t>(x) * ny_ + y] =
          std::max(0.0, (cur + change) * params_.energy_loss * 1.0f);
    }
  }
  air_.swap(air_next_);
  // Each building with the air cells it covers, in set order.
  const double cell_capacity = params_.air_cell_heat_capacity * static_cast<float>(params_.cell_size);
  for (std::size_t i : order_) {
    const double t = temperature(i);
    double delta = 0;
    for (const Cell& c : cells_[i]) {
      double& air = air_[static_cast<std::size_t>(c.x) * ny_ + c.y];
      const double transfer =
          (air - t) * params_.air_to_building_flow * 1.0f * c.cover * static_cast<double>(params_.cell_size);
      delta += transfer;
      air = air - transfer / cell_capacity;
    }
    energy_[i] += delta;
  }
  // Radiation, from the energies after the air exchange.
  std::vector<double> radiated(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = temperature(i) + 293;
    double r = (t * t * t * t) * wall_area_[i] * params_.radiation_coefficient * kStefanBoltzmann;
    if (r > energy_[i]) r = energy_[i];
    radiated[i] = r;
  }
  for (std::size_t i : order_) {
    for (const auto& [j, share] : connected_[i]) energy_[j] += radiated[i] * static_cast<double>(share);
    energy_[i] -= radiated[i];
  }
  for (std::size_t i : order_) cool(i);
  publish();
}

void ResqFireModel::publish() {
  for (std::size_t i = 0; i < buildings_.size(); ++i) {
    BuildingFire& b = buildings_[i];
    b.energy = energy_[i];
    b.fuel = fuel_[i];
    b.water = water_[i];
    b.ever_watered = watered_[i];
    b.ever_burnt = fuel_[i] < initial_fuel_[i];
    b.fieryness = fieryness(i);
  }
}

const BuildingFire* ResqFireModel::find(EntityId id) const {
  auto it = index_.find(id);
  return it == index_.end() ? nullptr : &buildings_[it->second];
}

double ResqFireModel::connection(EntityId from, EntityId to) const {
  auto a = index_.find(from), b = index_.find(to);
  if (a == index_.end() || b == index_.end()) return 0;
  for (const auto& [j, share] : connected_[a->second]) {
    if (j == b->second) return share;
  }
  return 0;
}

double ResqFireModel::air_temperature(double x, double y) const {
  const int cx = static_cast<int>(std::floor((x - min_x_) / params_.cell_size));
  const int cy = static_cast<int>(std::floor((y - min_y_) / params_.cell_size));
  if (cx < 0 || cy < 0 || cx >= nx_ || cy >= ny_) return 0;
  return air_[static_cast<std::size_t>(cx) * ny_ + cy];
}

std::unique_ptr<FireSimulation> make_fire_simulation(const EntityTable& world, const KernelConfig& config,
                                                     std::uint64_t seed,
                                                     std::shared_ptr<spdlog::logger> logger) {
  const std::string kind = config.get("fire-model.kind", "resq");
  if (kind == "outline")
    return std::make_unique<KernelFireModel>(world, FireParams::from_config(config), seed);
  if (kind == "resq") {
    return std::make_unique<ResqFireModel>(world, ResqFireParams::from_config(config),
                                           static_cast<std::int64_t>(seed), std::move(logger));
  }
  throw std::runtime_error("fire-model.kind '" + kind + "': expected outline or resq");
}

}  // namespace rcrs::kernel
