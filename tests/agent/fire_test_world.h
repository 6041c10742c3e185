#pragma once
/// @file A small hand-drawn world for the fire-team unit tests: a chain of roads along y = 0 (20 m apart),
/// a building north of each road, a refuge at the east end and fire brigades on the first roads.
///
///   B101  B102  B103  B104  B105  B106   R200 (refuge, north of road 6)
///    |     |     |     |     |     |      |
///   R1 -- R2 -- R3 -- R4 -- R5 -- R6 -- R7
///
/// Roads 1..7 at x = 0, 20 m, ..., 120 m; building 100+i at (x_i, 15 m) joined to road i; refuge 200 at
/// (120 m, 15 m) joined to road 7. Brigades 301..30n stand on road 1..n; station 400 is building 106's
/// neighbour in id only (a FireStation entity at (100 m, 40 m), no edges).

#include <vector>

#include "rcrs_protocol/entity.h"
#include "rcrs_protocol/urn.h"

namespace rcrs::agent::testing {

/// A square area of side 8 m around (x, y) whose first edges lead to `neighbours`.
inline Entity make_area(EntityId id, std::int32_t type, int x, int y, std::vector<EntityId> neighbours,
                        int area_m2 = 100) {
  Entity e(id, type);
  e.set(urn::prop::kX, x);
  e.set(urn::prop::kY, y);
  std::vector<Edge> edges;
  const int h = 4000;
  const int px[4] = {x - h, x + h, x + h, x - h};
  const int py[4] = {y - h, y - h, y + h, y + h};
  for (int i = 0; i < 4; ++i) {
    Edge ed{px[i], py[i], px[(i + 1) % 4], py[(i + 1) % 4], 0};
    edges.push_back(ed);
  }
  for (std::size_t i = 0; i < neighbours.size(); ++i) {
    Edge ed{x, y, x + 1, y + 1, neighbours[i]};
    edges.push_back(ed);
  }
  e.set(urn::prop::kEdges, edges);
  if (urn::is_building_type(type)) {
    e.set(urn::prop::kBuildingAreaGround, area_m2);
    e.set(urn::prop::kBuildingAreaTotal, area_m2);
    e.set(urn::prop::kFloors, 1);
  }
  return e;
}

/// A fire brigade on an area.
inline Entity make_brigade(EntityId id, EntityId area, int x, int y, int water) {
  Entity e(id, urn::entity::kFireBrigade);
  e.set(urn::prop::kX, x);
  e.set(urn::prop::kY, y);
  e.set(urn::prop::kPosition, area);
  e.set(urn::prop::kWaterQuantity, water);
  e.set(urn::prop::kHp, 10000);
  e.set(urn::prop::kBuriedness, 0);
  return e;
}

/// The chain world with `brigades` brigades (ids 301..) and optionally a refuge and a station.
inline std::vector<Entity> chain_world(int brigades = 2, bool refuge = true, bool station = true,
                                       int water = 15000) {
  std::vector<Entity> out;
  for (int i = 1; i <= 7; ++i) {
    std::vector<EntityId> nb;
    if (i > 1) nb.push_back(i - 1);
    if (i < 7) nb.push_back(i + 1);
    if (i <= 6) nb.push_back(100 + i);
    if (i == 7 && refuge) nb.push_back(200);
    out.push_back(make_area(i, urn::entity::kRoad, (i - 1) * 20000, 0, nb));
  }
  for (int i = 1; i <= 6; ++i) {
    out.push_back(make_area(100 + i, urn::entity::kBuilding, (i - 1) * 20000, 15000, {i}, 100 * i));
  }
  if (refuge) out.push_back(make_area(200, urn::entity::kRefuge, 120000, 15000, {7}));
  if (station) out.push_back(make_area(400, urn::entity::kFireStation, 100000, 40000, {}));
  for (int b = 0; b < brigades; ++b) {
    out.push_back(make_brigade(301 + b, 1 + b, b * 20000, 0, water));
  }
  return out;
}

/// A change set seeing building `b` with fieryness `f`.
inline EntityChange see_building(EntityId b, int f) {
  EntityChange c;
  c.id = b;
  c.urn = urn::entity::kBuilding;
  c.properties.push_back(Property{urn::prop::kFieryness, f});
  c.properties.push_back(Property{urn::prop::kTemperature, f > 0 && f < 4 ? 100 : 0});
  return c;
}

/// A change set putting blockade `id` with `apexes` on `road` (the road's BLOCKADES list names it alone).
inline ChangeSet blockade_on(EntityId road, EntityId id, std::vector<std::int32_t> apexes) {
  EntityChange blk;
  blk.id = id;
  blk.urn = urn::entity::kBlockade;
  blk.properties.push_back(Property{urn::prop::kPosition, road});
  blk.properties.push_back(Property{urn::prop::kApexes, std::move(apexes)});
  EntityChange r;
  r.id = road;
  r.urn = urn::entity::kRoad;
  r.properties.push_back(Property{urn::prop::kBlockades, std::vector<std::int32_t>{id}});
  ChangeSet cs;
  cs.changes = {blk, r};
  return cs;
}

/// A change set putting blockade `id` on `road` as a 6 m square around (x, y): an agent standing there is inside it.
inline ChangeSet blockade_around(EntityId road, EntityId id, int x, int y) {
  return blockade_on(road, id,
                     {x - 3000, y - 3000, x + 3000, y - 3000, x + 3000, y + 3000, x - 3000, y + 3000});
}

/// A change set moving brigade `fb` to `area` at (x, y) with `water`.
inline EntityChange see_self(EntityId fb, EntityId area, int x, int y, int water) {
  EntityChange c;
  c.id = fb;
  c.urn = urn::entity::kFireBrigade;
  c.properties.push_back(Property{urn::prop::kPosition, area});
  c.properties.push_back(Property{urn::prop::kX, x});
  c.properties.push_back(Property{urn::prop::kY, y});
  c.properties.push_back(Property{urn::prop::kWaterQuantity, water});
  return c;
}

}  // namespace rcrs::agent::testing
