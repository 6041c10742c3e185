#include "planner/grid_world.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "planner/dynamics.h"

namespace rcrs::planner {

namespace {

void validate(const GridWorldSpec& spec) {
  if (spec.buildings < 0) {
    throw std::invalid_argument("GridWorldSpec.buildings must be >= 0");
  }
  if (spec.buildings_per_block < 1 || spec.buildings_per_block > 4) {
    throw std::invalid_argument("GridWorldSpec.buildings_per_block must be 1..4");
  }
  if (spec.road_subdivisions < 0) {
    throw std::invalid_argument("GridWorldSpec.road_subdivisions must be >= 0");
  }
  if (!(spec.block_m > 0) || !(spec.building_side_m > 0) || spec.building_side_m >= spec.block_m / 2) {
    throw std::invalid_argument("GridWorldSpec: need 0 < building_side_m < block_m / 2");
  }
  if (!(spec.area_min_m2 > 0) || spec.area_max_m2 < spec.area_min_m2) {
    throw std::invalid_argument("GridWorldSpec: need 0 < area_min_m2 <= area_max_m2");
  }
}

// The vertex of road intersection (i, j) (intersections are added first, row by row).
int intersection(int cols, int i, int j) { return j * (cols + 1) + i; }

// The (cols + 1) x (rows + 1) intersections and the roads between them, each cut into road_subdivisions + 1.
void add_roads(const GridWorldSpec& spec, int cols, int rows, World& w) {
  const double b = spec.block_m * 1000.0;
  for (int j = 0; j <= rows; ++j) {
    for (int i = 0; i <= cols; ++i) {
      Vertex v;
      v.kind = VertexKind::kRoad;
      v.centroid = {i * b, j * b};
      w.add_vertex(v);
    }
  }
  auto road_line = [&](int from, int to) {
    int prev = from;
    const PointMm p = w.vertex(from).centroid;
    const PointMm q = w.vertex(to).centroid;
    for (int s = 1; s <= spec.road_subdivisions; ++s) {
      const double t = static_cast<double>(s) / (spec.road_subdivisions + 1);
      Vertex v;
      v.kind = VertexKind::kRoad;
      v.centroid = {p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)};
      const int mid = w.add_vertex(v);
      w.add_edge(prev, mid);
      prev = mid;
    }
    w.add_edge(prev, to);
  };
  for (int j = 0; j <= rows; ++j) {
    for (int i = 0; i <= cols; ++i) {
      if (i < cols) {
        road_line(intersection(cols, i, j), intersection(cols, i + 1, j));
      }
      if (j < rows) {
        road_line(intersection(cols, i, j), intersection(cols, i, j + 1));
      }
    }
  }
}

// Up to buildings_per_block square buildings per block, each linked to the block's nearest corner.
void add_buildings(const GridWorldSpec& spec, int cols, int blocks, std::mt19937_64& rng, World& w) {
  const double b = spec.block_m * 1000.0;
  const double half = spec.building_side_m * 500.0;
  int placed = 0;
  for (int blk = 0; blk < blocks && placed < spec.buildings; ++blk) {
    const int bi = blk % cols;
    const int bj = blk / cols;
    for (int q = 0; q < spec.buildings_per_block && placed < spec.buildings; ++q, ++placed) {
      const int qx = q % 2;
      const int qy = q / 2;
      Vertex v;
      v.kind = VertexKind::kBuilding;
      v.centroid = {(bi + 0.25 + 0.5 * qx) * b, (bj + 0.25 + 0.5 * qy) * b};
      v.footprint = {{v.centroid.x - half, v.centroid.y - half},
                     {v.centroid.x + half, v.centroid.y - half},
                     {v.centroid.x + half, v.centroid.y + half},
                     {v.centroid.x - half, v.centroid.y + half}};
      v.area_m2 = spec.area_min_m2 + uniform01(rng) * (spec.area_max_m2 - spec.area_min_m2);
      const int id = w.add_vertex(v);
      w.add_edge(id, intersection(cols, bi + qx, bj + qy));
    }
  }
}

// A deterministic random subset of non_flammable_fraction of the buildings is made non-flammable.
void add_refuges(const GridWorldSpec& spec, std::mt19937_64& rng, World& w) {
  // Refuges: a deterministic random subset is non-flammable.
  const auto refuges = static_cast<int>(std::lround(spec.non_flammable_fraction * spec.buildings));
  if (refuges > 0) {
    // World is append-only; rebuild with the flags set.
    std::vector<int> order(static_cast<std::size_t>(spec.buildings));
    std::iota(order.begin(), order.end(), 0);
    for (int k = 0; k < refuges && k < spec.buildings; ++k) {
      const auto pick = static_cast<std::size_t>(k) +
                        static_cast<std::size_t>(uniform01(rng) * static_cast<double>(spec.buildings - k));
      std::swap(order[static_cast<std::size_t>(k)], order[std::min(pick, order.size() - 1)]);
    }
    std::vector<std::uint8_t> refuge(static_cast<std::size_t>(w.size()), 0);
    for (int k = 0; k < refuges && k < spec.buildings; ++k) {
      refuge[static_cast<std::size_t>(
          w.buildings()[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])])] = 1;
    }
    World copy;
    for (int v = 0; v < w.size(); ++v) {
      Vertex x = w.vertex(v);
      if (refuge[static_cast<std::size_t>(v)]) {
        x.flammable = false;
      }
      copy.add_vertex(std::move(x));
    }
    for (int v = 0; v < w.size(); ++v) {
      for (const Neighbour& n : w.neighbours(v)) {
        if (n.vertex > v) {
          copy.add_edge(v, n.vertex, n.length_mm);
        }
      }
    }
    w = std::move(copy);
  }
}

}  // namespace

World make_grid_world(const GridWorldSpec& spec) {
  validate(spec);
  std::mt19937_64 rng(spec.seed);
  const int blocks = std::max(1, (spec.buildings + spec.buildings_per_block - 1) / spec.buildings_per_block);
  const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(blocks))));
  const int rows = (blocks + cols - 1) / cols;
  World w;
  add_roads(spec, cols, rows, w);
  add_buildings(spec, cols, blocks, rng, w);
  add_refuges(spec, rng, w);
  w.compute_near_buildings(spec.near_radius_m);
  return w;
}

World make_district(int buildings, int total_vertices, std::uint64_t seed, double near_radius_m) {
  GridWorldSpec spec;
  spec.buildings = buildings;
  spec.seed = seed;
  spec.near_radius_m = near_radius_m;
  spec.road_subdivisions = 0;
  World w = make_grid_world(spec);
  if (w.size() > total_vertices) {
    throw std::invalid_argument("make_district: " + std::to_string(buildings) + " buildings need at least " +
                                std::to_string(w.size()) + " vertices, asked for " +
                                std::to_string(total_vertices));
  }
  for (int s = 1;; ++s) {
    spec.road_subdivisions = s;
    World bigger = make_grid_world(spec);
    if (bigger.size() > total_vertices) {
      break;
    }
    w = std::move(bigger);
  }
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  std::vector<int> roads;
  for (int v = 0; v < w.size(); ++v) {
    if (!w.is_building(v)) {
      roads.push_back(v);
    }
  }
  while (w.size() < total_vertices) {
    const int at = roads[static_cast<std::size_t>(uniform01(rng) * static_cast<double>(roads.size()))];
    Vertex v;
    v.kind = VertexKind::kRoad;
    v.centroid = {w.vertex(at).centroid.x + 7000.0, w.vertex(at).centroid.y - 7000.0};
    const int id = w.add_vertex(v);
    w.add_edge(at, id);
  }
  w.compute_near_buildings(near_radius_m);
  return w;
}

State make_random_state(const World& world, int agents, int burning, std::uint64_t seed, bool with_water) {
  std::mt19937_64 rng(seed);
  std::vector<int> flammable;
  for (int b : world.buildings()) {
    if (world.vertex(b).flammable) {
      flammable.push_back(b);
    }
  }
  if (burning > static_cast<int>(flammable.size())) {
    throw std::invalid_argument("make_random_state: " + std::to_string(burning) + " fires but only " +
                                std::to_string(flammable.size()) + " flammable buildings");
  }
  if (agents > 0 && world.size() == 0) {
    throw std::invalid_argument("make_random_state: empty world");
  }
  for (int k = 0; k < burning; ++k) {
    const auto pick =
        static_cast<std::size_t>(k) +
        static_cast<std::size_t>(uniform01(rng) *
                                 static_cast<double>(flammable.size() - static_cast<std::size_t>(k)));
    std::swap(flammable[static_cast<std::size_t>(k)], flammable[std::min(pick, flammable.size() - 1)]);
  }
  std::vector<int> fires(flammable.begin(), flammable.begin() + burning);
  std::vector<int> positions;
  for (int i = 0; i < agents; ++i) {
    positions.push_back(static_cast<int>(uniform01(rng) * world.size()) % world.size());
  }
  State s = State::make(world, std::move(positions), fires);
  if (with_water) {
    s.water_need.assign(static_cast<std::size_t>(world.size()), 0.0);
    for (int b : fires) {
      s.water_need[static_cast<std::size_t>(b)] = 3000.0 * world.vertex(b).area_m2 / 200.0;
    }
  }
  return s;
}

}  // namespace rcrs::planner
