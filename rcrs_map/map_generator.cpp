#include "rcrs_map/map_generator.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "rcrs_map/map_error.h"

namespace rcrs::map {

namespace {

using Mm = std::int64_t;  // integer millimetres: exact shared coordinates

struct Point {
  Mm x = 0;
  Mm y = 0;
  auto operator<=>(const Point&) const = default;
};

/// One polygon of the map with the neighbour across each edge (edge i goes from point i to point i+1).
struct Face {
  int id = 0;
  bool building = false;
  std::vector<Point> points;
  std::vector<int> neighbours;  // 0 = wall
  int floors = 1;
  int code = 0;
};

/// Uniform integer in [0, n) from a 64-bit generator (portable, unlike std::uniform_int_distribution).
std::uint64_t draw(std::mt19937_64& rng, std::uint64_t n) {
  return n == 0 ? 0 : rng() % n;
}

/// A weighted pick: index i with probability weights[i] / sum.
int pick(std::mt19937_64& rng, std::initializer_list<int> weights) {
  int total = 0;
  for (int w : weights) total += w;
  int r = static_cast<int>(draw(rng, static_cast<std::uint64_t>(total)));
  int i = 0;
  for (int w : weights) {
    if (r < w) return i;
    r -= w;
    ++i;
  }
  return i - 1;
}

template <typename T>
void shuffle(std::vector<T>& v, std::mt19937_64& rng) {
  for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[draw(rng, i)]);
}

std::string metres(Mm mm) {
  std::string frac = std::to_string(mm % 1000);
  return std::to_string(mm / 1000) + "." + std::string(3 - frac.size(), '0') + frac;
}

void check(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("map generator: " + what);
}

}  // namespace

GeneratedCity generate_city(const CityOptions& o) {
  check(o.buildings >= 1 && o.buildings <= 100000, "buildings must be in 1..100000");
  check(o.block_columns >= 1 && o.block_columns <= 100, "block_columns must be in 1..100");
  check(o.street_width_m >= 2 && o.street_width_m <= 100, "street_width_m must be in 2..100");
  check(o.gap_m > 0 && o.gap_m < o.slot_width_m / 2, "gap_m must be in (0, slot_width_m / 2)");
  check(o.slot_width_m >= 2 && o.slot_width_m <= 200, "slot_width_m must be in 2..200");
  check(o.min_depth_m >= 1 && o.max_depth_m >= o.min_depth_m && o.max_depth_m <= 200,
        "depths must satisfy 1 <= min_depth_m <= max_depth_m <= 200");
  const int special = o.fire_stations + o.refuges;
  check(o.fires >= 0 && o.fire_stations >= 0 && o.refuges >= 0 && o.hydrants >= 0 && o.fire_brigades >= 0 &&
            o.civilians >= 0 && o.police_forces >= 0 && o.ambulance_teams >= 0,
        "scenario counts must be >= 0");
  check(special + o.fires <= o.buildings, "fires + fire_stations + refuges must not exceed buildings");

  const Mm street = std::llround(o.street_width_m * 1000);
  const Mm slot = std::llround(o.slot_width_m * 1000);
  const Mm half_gap = std::llround(o.gap_m * 500);
  const Mm min_depth = std::llround(o.min_depth_m * 1000);
  const Mm max_depth = std::llround(o.max_depth_m * 1000);
  const int cols = o.block_columns;
  const Mm block_w = cols * slot;
  const Mm block_h = 2 * max_depth + 4000;  // two rows and at least 4 m of backyards between them

  // Enough blocks for the buildings, the city about square.
  const int slots_per_block = 2 * cols;
  const int blocks = (o.buildings + slots_per_block - 1) / slots_per_block;
  const double aspect = static_cast<double>(block_h + street) / static_cast<double>(block_w + street);
  int bx = std::max(1, static_cast<int>(std::ceil(std::sqrt(blocks * aspect))));
  int by = (blocks + bx - 1) / bx;
  bx = (blocks + by - 1) / by;
  const Mm pitch_x = block_w + street;
  const Mm pitch_y = block_h + street;
  auto X = [&](int i) { return static_cast<Mm>(i) * pitch_x; };
  auto Y = [&](int j) { return static_cast<Mm>(j) * pitch_y; };

  std::mt19937_64 rng(o.seed);
  // Which slots hold a building: slot index = ((j * bx + i) * 2 + row) * cols + k.
  const int total_slots = bx * by * slots_per_block;
  std::vector<int> order(static_cast<std::size_t>(total_slots));
  for (int s = 0; s < total_slots; ++s) order[static_cast<std::size_t>(s)] = s;
  shuffle(order, rng);
  std::vector<bool> filled(static_cast<std::size_t>(total_slots), false);
  for (int s = 0; s < o.buildings; ++s)
    filled[static_cast<std::size_t>(order[static_cast<std::size_t>(s)])] = true;

  // Ids: faces first (buildings, then roads), then nodes and edges, all in one id space as RCRS maps do.
  int next_id = 1;
  std::vector<int> building_id(static_cast<std::size_t>(total_slots), 0);
  for (int s = 0; s < total_slots; ++s) {
    if (filled[static_cast<std::size_t>(s)]) building_id[static_cast<std::size_t>(s)] = next_id++;
  }
  auto slot_index = [&](int i, int j, int row, int k) { return ((j * bx + i) * 2 + row) * cols + k; };
  auto building_at = [&](int i, int j, int row, int k) {
    if (i < 0 || i >= bx || j < 0 || j >= by) return 0;
    return building_id[static_cast<std::size_t>(slot_index(i, j, row, k))];
  };
  // Road ids: crossing (i, j) for i ≤ bx, j ≤ by; horizontal piece (i, j, k) for i < bx, j ≤ by;
  // vertical piece (i, j) for i ≤ bx, j < by.
  std::vector<int> crossing_id(static_cast<std::size_t>((bx + 1) * (by + 1)));
  std::vector<int> hpiece_id(static_cast<std::size_t>(bx * (by + 1) * cols));
  std::vector<int> vpiece_id(static_cast<std::size_t>((bx + 1) * by));
  for (int& id : crossing_id) id = next_id++;
  for (int& id : hpiece_id) id = next_id++;
  for (int& id : vpiece_id) id = next_id++;
  auto crossing = [&](int i, int j) {
    return (i < 0 || i > bx || j < 0 || j > by) ? 0 : crossing_id[static_cast<std::size_t>(j * (bx + 1) + i)];
  };
  auto hpiece = [&](int i, int j, int k) {
    return (i < 0 || i >= bx || j < 0 || j > by)
               ? 0
               : hpiece_id[static_cast<std::size_t>((j * bx + i) * cols + k)];
  };
  auto vpiece = [&](int i, int j) {
    return (i < 0 || i > bx || j < 0 || j >= by) ? 0 : vpiece_id[static_cast<std::size_t>(j * (bx + 1) + i)];
  };

  std::vector<Face> faces;
  faces.reserve(static_cast<std::size_t>(o.buildings) + crossing_id.size() + hpiece_id.size() +
                vpiece_id.size());
  // Buildings. Row 0 faces the street below (front = bottom edge), row 1 the street above (front = top edge).
  for (int j = 0; j < by; ++j) {
    for (int i = 0; i < bx; ++i) {
      for (int row = 0; row < 2; ++row) {
        for (int k = 0; k < cols; ++k) {
          const int id = building_at(i, j, row, k);
          if (id == 0) continue;
          const Mm depth =
              min_depth +
              static_cast<Mm>(draw(rng, static_cast<std::uint64_t>(max_depth - min_depth) / 500 + 1)) * 500;
          const Mm a = X(i) + street + k * slot + half_gap;
          const Mm b = X(i) + street + (k + 1) * slot - half_gap;
          Face f;
          f.id = id;
          f.building = true;
          f.floors = 1 + pick(rng, {2, 1, 1});  // the stock GIS floor rates 2 : 1 : 1
          f.code = pick(rng, {75, 20, 5});      // and building-code rates 75 : 20 : 5
          if (row == 0) {
            const Mm y0 = Y(j) + street;
            f.points = {{a, y0}, {b, y0}, {b, y0 + depth}, {a, y0 + depth}};
            f.neighbours = {hpiece(i, j, k), 0, 0, 0};
          } else {
            const Mm y1 = Y(j + 1);
            f.points = {{b, y1}, {a, y1}, {a, y1 - depth}, {b, y1 - depth}};
            f.neighbours = {hpiece(i, j + 1, k), 0, 0, 0};
          }
          faces.push_back(std::move(f));
        }
      }
    }
  }
  // Crossings.
  for (int j = 0; j <= by; ++j) {
    for (int i = 0; i <= bx; ++i) {
      Face f;
      f.id = crossing(i, j);
      const Mm x0 = X(i);
      const Mm y0 = Y(j);
      f.points = {{x0, y0}, {x0 + street, y0}, {x0 + street, y0 + street}, {x0, y0 + street}};
      f.neighbours = {vpiece(i, j - 1), hpiece(i, j, 0), vpiece(i, j), hpiece(i - 1, j, cols - 1)};
      faces.push_back(std::move(f));
    }
  }
  // Horizontal pieces: bottom side wall | entrance of the row-1 building below | wall, then the right side,
  // the top side (wall | entrance of the row-0 building above | wall) and the left side.
  for (int j = 0; j <= by; ++j) {
    for (int i = 0; i < bx; ++i) {
      for (int k = 0; k < cols; ++k) {
        Face f;
        f.id = hpiece(i, j, k);
        const Mm x0 = X(i) + street + k * slot;
        const Mm x1 = x0 + slot;
        const Mm y0 = Y(j);
        const Mm y1 = y0 + street;
        f.points = {{x0, y0}, {x0 + half_gap, y0}, {x1 - half_gap, y0}, {x1, y0},
                    {x1, y1}, {x1 - half_gap, y1}, {x0 + half_gap, y1}, {x0, y1}};
        const int right = k + 1 < cols ? hpiece(i, j, k + 1) : crossing(i + 1, j);
        const int left = k > 0 ? hpiece(i, j, k - 1) : crossing(i, j);
        f.neighbours = {0, building_at(i, j - 1, 1, k), 0, right, 0, building_at(i, j, 0, k), 0, left};
        faces.push_back(std::move(f));
      }
    }
  }
  // Vertical pieces between crossings (i, j) and (i, j + 1).
  for (int j = 0; j < by; ++j) {
    for (int i = 0; i <= bx; ++i) {
      Face f;
      f.id = vpiece(i, j);
      const Mm x0 = X(i);
      const Mm y0 = Y(j) + street;
      const Mm y1 = Y(j + 1);
      f.points = {{x0, y0}, {x0 + street, y0}, {x0 + street, y1}, {x0, y1}};
      f.neighbours = {crossing(i, j), 0, crossing(i, j + 1), 0};
      faces.push_back(std::move(f));
    }
  }

  // Nodes and edges, shared by coordinates.
  std::map<Point, int> node_ids;
  std::vector<Point> nodes;
  std::map<std::pair<int, int>, int> edge_ids;
  std::vector<std::pair<int, int>> edges;
  const int first_node_id = next_id;
  auto node = [&](Point p) {
    auto [it, inserted] = node_ids.emplace(p, 0);
    if (inserted) {
      it->second = next_id++;
      nodes.push_back(p);
    }
    return it->second;
  };
  for (const Face& f : faces) {
    for (const Point& p : f.points) node(p);
  }
  const int first_edge_id = next_id;
  struct DirectedRef {
    int edge;
    bool forward;
  };
  std::vector<std::vector<DirectedRef>> face_edges(faces.size());
  for (std::size_t fi = 0; fi < faces.size(); ++fi) {
    const Face& f = faces[fi];
    for (std::size_t e = 0; e < f.points.size(); ++e) {
      const int a = node_ids.at(f.points[e]);
      const int b = node_ids.at(f.points[(e + 1) % f.points.size()]);
      const auto key = std::minmax(a, b);
      auto [it, inserted] = edge_ids.emplace(key, 0);
      if (inserted) {
        it->second = next_id++;
        edges.push_back({a, b});  // first → second as met first
      }
      const auto& stored = edges[static_cast<std::size_t>(it->second - first_edge_id)];
      face_edges[fi].push_back({it->second, stored.first == a});
    }
  }

  // Write the GML in the server maps' layout.
  std::string g;
  g.reserve(nodes.size() * 190 + edges.size() * 190 + faces.size() * 500);
  g += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\n";
  g += "<rcr:map xmlns:rcr=\"urn:roborescue:map:gml\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" "
       "xmlns:gml=\"http://www.opengis.net/gml\">\n";
  g += "  <rcr:nodelist>\n";
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    g += "    <gml:Node gml:id=\"" + std::to_string(first_node_id + static_cast<int>(n)) + "\">\n";
    g += "      <gml:pointProperty>\n        <gml:Point>\n          <gml:coordinates>" + metres(nodes[n].x) +
         "," + metres(nodes[n].y) + "</gml:coordinates>\n        </gml:Point>\n      </gml:pointProperty>\n";
    g += "    </gml:Node>\n";
  }
  g += "  </rcr:nodelist>\n  <rcr:edgelist>\n";
  for (std::size_t e = 0; e < edges.size(); ++e) {
    g += "    <gml:Edge gml:id=\"" + std::to_string(first_edge_id + static_cast<int>(e)) + "\">\n";
    g += "      <gml:directedNode orientation=\"-\" xlink:href=\"#" + std::to_string(edges[e].first) +
         "\"/>\n";
    g += "      <gml:directedNode orientation=\"+\" xlink:href=\"#" + std::to_string(edges[e].second) +
         "\"/>\n";
    g += "    </gml:Edge>\n";
  }
  g += "  </rcr:edgelist>\n";
  auto write_faces = [&](bool buildings) {
    g += buildings ? "  <rcr:buildinglist>\n" : "  <rcr:roadlist>\n";
    for (std::size_t fi = 0; fi < faces.size(); ++fi) {
      const Face& f = faces[fi];
      if (f.building != buildings) continue;
      g += std::string("    <rcr:") + (buildings ? "building" : "road") + " gml:id=\"" +
           std::to_string(f.id) + "\">\n";
      if (buildings) {
        g += "      <gml:Face rcr:floors=\"" + std::to_string(f.floors) + "\" rcr:buildingcode=\"" +
             std::to_string(f.code) + "\" rcr:importance=\"1\">\n";
      } else {
        g += "      <gml:Face>\n";
      }
      for (std::size_t e = 0; e < face_edges[fi].size(); ++e) {
        const DirectedRef& d = face_edges[fi][e];
        g += std::string("        <gml:directedEdge orientation=\"") + (d.forward ? "+" : "-") +
             "\" xlink:href=\"#" + std::to_string(d.edge) + "\"";
        if (f.neighbours[e] != 0) g += " rcr:neighbour=\"" + std::to_string(f.neighbours[e]) + "\"";
        g += "/>\n";
      }
      g += std::string("      </gml:Face>\n    </rcr:") + (buildings ? "building" : "road") + ">\n";
    }
    g += buildings ? "  </rcr:buildinglist>\n" : "  </rcr:roadlist>\n";
  };
  write_faces(true);
  write_faces(false);
  g += "  <rcr:spacelist/>\n</rcr:map>\n";

  // The scenario: distinct buildings for stations, refuges and fires; agents on roads.
  GeneratedCity city;
  city.gml = std::move(g);
  city.blocks_x = bx;
  city.blocks_y = by;
  std::vector<EntityId> buildings;
  std::vector<EntityId> roads;
  for (const Face& f : faces) (f.building ? buildings : roads).push_back(f.id);
  city.building_count = static_cast<int>(buildings.size());
  city.road_count = static_cast<int>(roads.size());
  shuffle(buildings, rng);
  std::size_t next_building = 0;
  Scenario& s = city.scenario;
  for (int n = 0; n < o.fire_stations; ++n) s.fire_stations.push_back(buildings[next_building++]);
  for (int n = 0; n < o.refuges; ++n) s.refuges.push_back({buildings[next_building++], 1000, 1000});
  for (int n = 0; n < o.fires; ++n) s.fires.push_back(buildings[next_building++]);
  std::sort(s.fires.begin(), s.fires.end());
  auto random_road = [&] { return roads[draw(rng, roads.size())]; };
  std::vector<EntityId> hydrant_roads = roads;
  shuffle(hydrant_roads, rng);
  for (int n = 0; n < o.hydrants && n < static_cast<int>(hydrant_roads.size()); ++n) {
    s.hydrants.push_back(hydrant_roads[static_cast<std::size_t>(n)]);
  }
  for (int n = 0; n < o.fire_brigades; ++n) s.fire_brigades.push_back(random_road());
  for (int n = 0; n < o.police_forces; ++n) s.police_forces.push_back(random_road());
  for (int n = 0; n < o.ambulance_teams; ++n) s.ambulance_teams.push_back(random_road());
  for (int n = 0; n < o.civilians; ++n) s.civilians.push_back(buildings[draw(rng, buildings.size())]);
  return city;
}

void write_city(const GeneratedCity& city, const std::filesystem::path& dir) {
  const std::filesystem::path map_dir = dir / "map";
  std::error_code ec;
  std::filesystem::create_directories(map_dir, ec);
  if (ec) throw MapError(map_dir.string(), "", 0, "cannot create folder: " + ec.message());
  auto write = [](const std::filesystem::path& file, const std::string& text) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) throw MapError(file.string(), "", 0, "cannot write file");
  };
  write(map_dir / "map.gml", city.gml);
  write(map_dir / "scenario.xml", write_scenario(city.scenario));
}

}  // namespace rcrs::map
