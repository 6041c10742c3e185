#pragma once
/// @file A hand-made world for the mini kernel's unit tests: a row of square roads along y = 0..10 m with
/// buildings north of them, plus a refuge and a hydrant.
///
///   y 10..20 m:  [B 101][B 102][Refuge 103]  ...            (buildings, 10 m squares, walls except south)
///   y  0..10 m:  [R 1  ][R 2  ][R 3      ][Hydrant 4][R 5] (roads, 10 m squares, passable east/west)
/// Building 10k sits above road k and opens onto it. Brigades 500, 501 start on road 1; station 600 is
/// building 102 in the scenario list (here a FireStation entity of its own id 600 above road 5).

#include <cstdint>
#include <vector>

#include "rcrs_protocol/entity.h"
#include "rcrs_protocol/urn.h"
#include "mini_kernel/kernel_engine.h"

namespace rcrs::kernel::test {

/// A square area [x0, x0 + 10000] × [y0, y0 + 10000] with the given neighbours (W, S, E, N; 0 = wall).
inline Entity square(EntityId id, std::int32_t type, int x0, int y0, EntityId w, EntityId s, EntityId e,
                     EntityId n) {
  Entity a(id, type);
  const int x1 = x0 + 10000, y1 = y0 + 10000;
  a.set(urn::prop::kX, std::int32_t{x0 + 5000});
  a.set(urn::prop::kY, std::int32_t{y0 + 5000});
  a.set(
      urn::prop::kEdges,
      std::vector<Edge>{{x0, y1, x0, y0, w}, {x0, y0, x1, y0, s}, {x1, y0, x1, y1, e}, {x1, y1, x0, y1, n}});
  if (urn::is_building_type(type)) {
    a.set(urn::prop::kFloors, std::int32_t{1});
    a.set(urn::prop::kBuildingCode, std::int32_t{0});
    a.set(urn::prop::kBuildingAttributes, std::int32_t{0});
    a.set(urn::prop::kBuildingAreaGround, std::int32_t{100});
    a.set(urn::prop::kBuildingAreaTotal, std::int32_t{100});
    a.set(urn::prop::kImportance, std::int32_t{1});
    a.set(urn::prop::kCapacity, std::int32_t{0});
    a.set(urn::prop::kFieryness, std::int32_t{0});
    a.set(urn::prop::kBrokenness, std::int32_t{0});
    a.set(urn::prop::kIgnition, false);
  }
  return a;
}

/// A fire brigade on `area` at (x, y) with a full tank.
inline Entity brigade(EntityId id, EntityId area, int x, int y, int water = 15000) {
  Entity h(id, urn::entity::kFireBrigade);
  h.set(urn::prop::kX, std::int32_t{x});
  h.set(urn::prop::kY, std::int32_t{y});
  h.set(urn::prop::kPosition, std::int32_t{area});
  h.set(urn::prop::kPositionHistory, std::vector<std::int32_t>{});
  h.set(urn::prop::kDirection, std::int32_t{0});
  h.set(urn::prop::kStamina, std::int32_t{10000});
  h.set(urn::prop::kHp, std::int32_t{10000});
  h.set(urn::prop::kDamage, std::int32_t{0});
  h.set(urn::prop::kBuriedness, std::int32_t{0});
  h.set(urn::prop::kTravelDistance, std::int32_t{0});
  h.set(urn::prop::kWaterQuantity, std::int32_t{water});
  return h;
}

/// The row world: roads 1,2,3,5 and hydrant 4 (x = 0..50 m), buildings 101, 102, refuge 103 above roads 1..3,
/// a fire station 600 above road 5, a far road chain 6..9 (x = 100..140 m, not connected), brigades 500/501
/// on road 1 and 502 on far road 9 (x 135 m).
inline KernelScenario row_world(std::vector<EntityId> fires = {}) {
  using namespace urn::entity;
  KernelScenario s;
  s.world.insert(square(1, kRoad, 0, 0, 0, 0, 2, 101));
  s.world.insert(square(2, kRoad, 10000, 0, 1, 0, 3, 102));
  s.world.insert(square(3, kRoad, 20000, 0, 2, 0, 4, 103));
  s.world.insert(square(4, kHydrant, 30000, 0, 3, 0, 5, 0));
  s.world.insert(square(5, kRoad, 40000, 0, 4, 0, 0, 600));
  s.world.insert(square(101, kBuilding, 0, 10000, 0, 1, 0, 0));
  s.world.insert(square(102, kBuilding, 10000, 10000, 0, 2, 0, 0));
  s.world.insert(square(103, kRefuge, 20000, 10000, 0, 3, 0, 0));
  s.world.insert(square(600, kFireStation, 40000, 10000, 0, 5, 0, 0));
  s.world.insert(square(6, kRoad, 100000, 0, 0, 0, 7, 0));
  s.world.insert(square(7, kRoad, 110000, 0, 6, 0, 8, 0));
  s.world.insert(square(8, kRoad, 120000, 0, 7, 0, 9, 0));
  s.world.insert(square(9, kRoad, 130000, 0, 8, 0, 0, 0));
  s.world.insert(brigade(500, 1, 5000, 5000));
  s.world.insert(brigade(501, 1, 5000, 5000));
  s.world.insert(brigade(502, 9, 135000, 5000));
  s.agents = {{500, kFireBrigade, false},
              {501, kFireBrigade, false},
              {502, kFireBrigade, false},
              {600, kFireStation, false}};
  s.fires = std::move(fires);
  return s;
}

}  // namespace rcrs::kernel::test
