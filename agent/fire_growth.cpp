#include "agent/fire_growth.h"

#include <algorithm>
#include <array>

namespace rcrs::agent {

namespace {

/// Median growth factors of fieryness 1, measured at these temperatures (bands 0-100, 100-200, ... taken at
/// their middles); linear in between, flat beyond the ends.
struct Band {
  double temperature;
  double factor;
};
constexpr std::array<Band, 5> kWood{{{50, 1.342}, {150, 1.325}, {250, 1.258}, {350, 1.199}, {450, 1.140}}};
constexpr std::array<Band, 3> kSteel{{{50, 1.145}, {150, 1.089}, {250, 1.080}}};
constexpr std::array<Band, 3> kConcrete{{{50, 1.077}, {150, 1.052}, {250, 1.043}}};

template <std::size_t N>
double interpolate(const std::array<Band, N>& bands, double t) {
  if (t <= bands.front().temperature) return bands.front().factor;
  for (std::size_t i = 1; i < N; ++i) {
    if (t <= bands[i].temperature) {
      const double f = (t - bands[i - 1].temperature) / (bands[i].temperature - bands[i - 1].temperature);
      return bands[i - 1].factor + f * (bands[i].factor - bands[i - 1].factor);
    }
  }
  return bands.back().factor;
}

}  // namespace

Material material_of(int building_code) {
  switch (building_code) {
    case 1:
      return Material::kSteel;
    case 2:
      return Material::kConcrete;
    default:
      return Material::kWood;
  }
}

double water_per_m2_degree(Material m) {
  constexpr double kFloorHeightM = 3.0;
  constexpr double kEnergyPerWater = 20.0;
  const double capacity = m == Material::kSteel ? 1.0 : m == Material::kConcrete ? 1.5 : 1.1;
  return capacity * kFloorHeightM / kEnergyPerWater;
}

double peak_temperature(Material m) {
  switch (m) {
    case Material::kSteel:
      return 500.0;
    case Material::kConcrete:
      return 300.0;
    default:
      return 900.0;
  }
}

double growth_per_step(Material m, int fieryness, double temperature) {
  if (fieryness >= 3) return 0.98;  // little fuel left: it cools
  if (fieryness == 2) return m == Material::kWood ? 1.03 : 1.01;
  switch (m) {
    case Material::kSteel:
      return interpolate(kSteel, temperature);
    case Material::kConcrete:
      return interpolate(kConcrete, temperature);
    default:
      return interpolate(kWood, temperature);
  }
}

namespace {

/// One step's unwatered growth of a fire at `temperature`, never past its material's peak, or past the
/// temperature it was seen at when that was hotter.
double grown(Material m, int fieryness, double temperature, double seen) {
  return std::min(std::max(seen, peak_temperature(m)),
                  temperature * growth_per_step(m, fieryness, temperature));
}

}  // namespace

FireEstimate carry_forward(Material m, int fieryness, double temperature, double area_m2,
                           const std::vector<double>& water) {
  const double per_degree = water_per_m2_degree(m) * std::max(area_m2, 1.0);
  FireEstimate e{std::max(0.0, temperature), false};
  const double seen = e.temperature;
  for (const double w : water) {
    // resq-fire's step: the water lands, the fire burns, the water cools what there is.
    e.temperature = grown(m, fieryness, e.temperature, seen) - std::max(0.0, w) / per_degree;
    if (e.temperature < kIgnitionDegrees) {
      e.temperature = std::max(0.0, e.temperature);
      e.out = true;
      return e;
    }
  }
  return e;
}

double water_to_put_out(Material m, int fieryness, double temperature, double area_m2, double target) {
  const double per_degree = water_per_m2_degree(m) * std::max(area_m2, 1.0);
  const double hot = grown(m, fieryness, temperature, temperature);
  return std::max(0.0, per_degree * (hot - std::min(target, kIgnitionDegrees)));
}

double saved_share(int fieryness) {
  switch (fieryness) {
    case 2:
      return 0.5;
    case 3:
      return 0.25;
    default:
      return 0.75;
  }
}

}  // namespace rcrs::agent
