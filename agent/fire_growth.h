#pragma once
/// @file How a fire grows and how much water puts it out, after resq-fire (the fire simulator competitions
/// use). A building holds energy = temperature × capacity, capacity = volume × the material's heat capacity
/// (wood 1.1, steel 1.0, concrete 1.5 per m³; a floor is 3 m high), and one unit of water removes 20 energy.
/// Each step it burns fuel × temperature × 0.15 / 1000 of new energy, so while most of its fuel is left
/// (fieryness 1) its temperature grows by a share of itself, not by a fixed number of degrees, and a fire
/// stops burning once its temperature is below the ignition point, 47 degrees. The growth per step below was
/// measured on 60 real-kernel games (the fire simulator's energy log, unwatered burning buildings: the median
/// factor per material, fieryness and temperature band); a wood fire of fieryness 1 grows by a third of its
/// temperature a step when young and by a seventh at 450 degrees, steel by 8–15 %, concrete by 4–8 %, and
/// a building past fieryness 1 hardly grows at all.

#include <vector>

namespace rcrs::agent {

/// How the team estimates a fire's water need (water.model).
enum class WaterModel {
  /// water.per-m2-degree × total area × temperature, the temperature grown by water.heat-rate degrees a cycle
  /// since it was seen, less the water sent since.
  kLinear,
  /// resq-fire's physics (fire_growth.h): the temperature grows by a share of itself per cycle, by material
  /// and fieryness, the water sent since the sighting is applied cycle by cycle, and the need is what takes
  /// the fire below the ignition point in the coming step.
  kResq,
  /// kResq where the team's water is finite (no refuge or hydrant on the map), else kLinear: measured better
  /// on the paper's no-refuge scenarios, even on Sakae with refuges (0.751 against 0.759 without the station,
  /// 0.759 against 0.755 with it).
  kAuto,
};

/// What putting a fire out is worth, to the fires' funding and to the planner's reward.
enum class FireReward {
  /// The planner rewards a fire's own area; funding ranks by its area plus half its unburnt neighbours'.
  kArea,
  /// Both use the fire's area plus half the area of its unburnt neighbours within `spread_risk_m`.
  kThreat,
  /// As kThreat, but the fire's own area counts only as far as putting it out now saves it: the score's
  /// factors of the states it is put out into (heating → minor damage 0.75, burning → moderate 0.5,
  /// inferno → severe 0.25); a fire that has burnt long is worth what it still threatens.
  kSaved,
};

/// The score factor of the state a fire of this fieryness is put out into (heating → minor damage 0.75,
/// burning → moderate 0.5, inferno → severe 0.25; the building-damage score's factors). A fire whose
/// fieryness is not known (anything but 1–3) counts as heating.
double saved_share(int fieryness);

/// resq-fire's building materials (BUILDING_CODE).
enum class Material { kWood = 0, kSteel = 1, kConcrete = 2 };

/// The material of a BUILDING_CODE (unknown codes: wood, the map default).
Material material_of(int building_code);

/// Water that lowers one m² of total area by one degree (capacity per m² of floor × 3 m / 20 per unit):
/// wood 0.165, steel 0.15, concrete 0.225.
double water_per_m2_degree(Material m);

/// The factor by which an unwatered burning building's temperature grows in one step.
double growth_per_step(Material m, int fieryness, double temperature);

/// resq-fire's ignition point (every material), degrees.
inline constexpr double kIgnitionDegrees = 47.0;

/// The hottest an unwatered fire of this material gets: fuel runs out before the growth above would take it
/// further (the highest temperature of any building in 40 real-kernel games' energy logs, rounded up: wood
/// 871 degrees, steel 496, concrete 277). Carrying a fire forward never takes it past this (or past the
/// sighting's own temperature, when that was higher).
double peak_temperature(Material m);

/// One building's fire, carried forward step by step from a sighting.
struct FireEstimate {
  double temperature = 0;  ///< Estimated temperature now.
  bool out = false;        ///< The water sent brought it below the ignition point.
};

/// The temperature of a fire `temperature` degrees at a sighting, `water[i]` units sent onto it in the i-th
/// step after the sighting (a spray of the sighting's cycle acts in its step), for `water.size()` steps;
/// `area_m2` is its total area. A fire the water brings below the ignition point is out (a later step's
/// water does not relight it).
FireEstimate carry_forward(Material m, int fieryness, double temperature, double area_m2,
                           const std::vector<double>& water);

/// Water that puts out, in the coming step, a fire of `temperature` degrees now: enough to take away its
/// energy and what it burns in that step down to `target` degrees (the ignition point: just out; lower: out
/// with a margin, as a building left warm heats its neighbours and may light again).
double water_to_put_out(Material m, int fieryness, double temperature, double area_m2,
                        double target = kIgnitionDegrees);

}  // namespace rcrs::agent
