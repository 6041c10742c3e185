#include "rcrs_map/gml_map.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <unordered_map>

#include "rcrs_map/map_error.h"
#include "rcrs_map/polygon.h"
#include "rcrs_map/xml_support.h"
#include "rcrs_protocol/urn.h"

namespace rcrs::map {

namespace {

using detail::attribute;
using detail::is;
using detail::XmlDocument;

struct GmlNode {
  double x = 0;
  double y = 0;
};

struct GmlEdge {
  int first = 0;   // node id of the edge's start ("-" end)
  int second = 0;  // node id of the edge's end
};

struct GmlDirectedEdge {
  int edge = 0;
  bool forward = true;     // orientation "+"
  EntityId neighbour = 0;  // 0 = wall
  pugi::xml_node element;
};

struct GmlFace {
  EntityId id = 0;
  bool building = false;
  int floors = 1;
  int code = 0;
  int importance = 1;
  std::vector<GmlDirectedEdge> edges;
  pugi::xml_node element;  // the rcr:building / rcr:road element
};

/// The id behind an `xlink:href="#123"` reference.
int reference(const XmlDocument& doc, const pugi::xml_node& node) {
  const pugi::xml_attribute href = attribute(node, "href");
  if (!href) throw doc.error(node, "missing xlink:href");
  std::string_view v = href.value();
  if (!v.empty() && v.front() == '#') v.remove_prefix(1);
  int id = 0;
  if (!detail::parse_int(v, id)) {
    throw doc.error(node,
                    std::string("xlink:href=\"") + href.value() + "\" is not a reference to a numeric id");
  }
  return id;
}

int element_id(const XmlDocument& doc, const pugi::xml_node& node) {
  return doc.int_attribute(node, "id", 0, /*required=*/true);
}

pugi::xml_node child(const pugi::xml_node& parent, std::string_view name) {
  for (pugi::xml_node c = parent.first_child(); c; c = c.next_sibling()) {
    if (is(c, name)) return c;
  }
  return {};
}

/// The first descendant element with this local name.
pugi::xml_node descendant(const pugi::xml_node& parent, std::string_view name) {
  for (pugi::xml_node c = parent.first_child(); c; c = c.next_sibling()) {
    if (c.type() != pugi::node_element) continue;
    if (is(c, name)) return c;
    if (pugi::xml_node d = descendant(c, name)) return d;
  }
  return {};
}

void read_nodes(const XmlDocument& doc, const pugi::xml_node& list, std::unordered_map<int, GmlNode>& nodes) {
  for (pugi::xml_node n = list.first_child(); n; n = n.next_sibling()) {
    if (!is(n, "Node")) continue;
    const int id = element_id(doc, n);
    const pugi::xml_node coords = descendant(n, "coordinates");
    if (!coords) throw doc.error(n, "missing gml:coordinates");
    const std::string text = coords.child_value();
    const auto comma = text.find(',');
    GmlNode node;
    if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos ||
        !detail::parse_double(std::string_view(text).substr(0, comma), node.x) ||
        !detail::parse_double(std::string_view(text).substr(comma + 1), node.y)) {
      throw doc.error(n, "bad coordinates \"" + text + "\" (expected \"x,y\" in metres)");
    }
    // The kernel stores mm in int32: keep well inside that range.
    if (std::abs(node.x) > 1e6 || std::abs(node.y) > 1e6) {
      throw doc.error(n, "coordinates \"" + text + "\" out of range (|x|, |y| ≤ 1,000,000 m)");
    }
    if (!nodes.emplace(id, node).second) throw doc.error(n, "duplicate node id " + std::to_string(id));
  }
}

void read_edges(const XmlDocument& doc, const pugi::xml_node& list,
                const std::unordered_map<int, GmlNode>& nodes, std::unordered_map<int, GmlEdge>& edges) {
  for (pugi::xml_node e = list.first_child(); e; e = e.next_sibling()) {
    if (!is(e, "Edge")) continue;
    const int id = element_id(doc, e);
    std::vector<int> ends;
    std::vector<std::string_view> orientations;
    for (pugi::xml_node d = e.first_child(); d; d = d.next_sibling()) {
      if (!is(d, "directedNode")) continue;
      const int node = reference(doc, d);
      if (!nodes.contains(node)) {
        throw doc.error(e, "directedNode refers to unknown node #" + std::to_string(node));
      }
      ends.push_back(node);
      orientations.push_back(d.attribute("orientation").value());
    }
    if (ends.size() != 2) {
      throw doc.error(e, "an edge needs exactly 2 gml:directedNode, found " + std::to_string(ends.size()));
    }
    // The kernel takes the start from the node with orientation "-" and the end from the "+" one.
    if (orientations[0] == "+" && orientations[1] == "-") std::swap(ends[0], ends[1]);
    if (!edges.emplace(id, GmlEdge{ends[0], ends[1]}).second) {
      throw doc.error(e, "duplicate edge id " + std::to_string(id));
    }
  }
}

void read_faces(const XmlDocument& doc, const pugi::xml_node& list, bool building,
                const std::unordered_map<int, GmlEdge>& edges, std::vector<GmlFace>& faces) {
  const std::string_view tag = building ? "building" : "road";
  for (pugi::xml_node s = list.first_child(); s; s = s.next_sibling()) {
    if (!is(s, tag)) continue;
    GmlFace face;
    face.id = element_id(doc, s);
    if (face.id <= 0) throw doc.error(s, "an area id must be positive");
    face.building = building;
    face.element = s;
    const pugi::xml_node f = child(s, "Face");
    if (!f) throw doc.error(s, "missing gml:Face");
    if (building) {
      face.floors = doc.int_attribute(f, "floors", 1, false);
      face.code = doc.int_attribute(f, "buildingcode", 0, false);
      face.importance = doc.int_attribute(f, "importance", 1, false);
      if (face.floors < 1) throw doc.error(f, "rcr:floors must be ≥ 1");
      if (face.code < 0) throw doc.error(f, "rcr:buildingcode must be ≥ 0");
    }
    for (pugi::xml_node d = f.first_child(); d; d = d.next_sibling()) {
      if (!is(d, "directedEdge")) continue;
      GmlDirectedEdge de;
      de.element = d;
      de.edge = reference(doc, d);
      if (!edges.contains(de.edge)) throw doc.error(d, "refers to unknown edge #" + std::to_string(de.edge));
      const std::string_view orientation = d.attribute("orientation").value();
      if (orientation != "+" && orientation != "-") {
        throw doc.error(d, "orientation must be \"+\" or \"-\", not \"" + std::string(orientation) + "\"");
      }
      de.forward = orientation == "+";
      de.neighbour = doc.int_attribute(d, "neighbour", 0, false);
      if (de.neighbour < 0) throw doc.error(d, "rcr:neighbour must be a positive area id");
      face.edges.push_back(de);
    }
    if (face.edges.size() < 3) {
      throw doc.error(s,
                      "a face needs at least 3 directed edges, found " + std::to_string(face.edges.size()));
    }
    faces.push_back(std::move(face));
  }
}

}  // namespace

std::string read_text_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw MapError(file.string(), "", 0, "cannot open file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw MapError(file.string(), "", 0, "cannot read file");
  return std::move(buffer).str();
}

GmlMap load_gml_map(const std::filesystem::path& file, const GmlImportOptions& options) {
  return parse_gml_map(read_text_file(file), file.string(), options);
}

GmlMap parse_gml_map(std::string_view xml, const std::string& source_name, const GmlImportOptions& options) {
  const XmlDocument doc{std::string(xml), source_name};
  const pugi::xml_node root = doc.root();
  if (!is(root, "map")) throw doc.error(root, "the root element must be rcr:map");

  std::unordered_map<int, GmlNode> nodes;
  std::unordered_map<int, GmlEdge> edges;
  std::vector<GmlFace> faces;
  bool saw_nodes = false;
  for (pugi::xml_node list = root.first_child(); list; list = list.next_sibling()) {
    if (is(list, "nodelist")) {
      read_nodes(doc, list, nodes);
      saw_nodes = true;
    }
  }
  if (!saw_nodes || nodes.empty()) throw doc.error(root, "missing or empty rcr:nodelist");
  for (pugi::xml_node list = root.first_child(); list; list = list.next_sibling()) {
    if (is(list, "edgelist")) read_edges(doc, list, nodes, edges);
  }
  for (pugi::xml_node list = root.first_child(); list; list = list.next_sibling()) {
    if (is(list, "buildinglist")) read_faces(doc, list, true, edges, faces);
    if (is(list, "roadlist")) read_faces(doc, list, false, edges, faces);
  }

  GmlMap map;
  map.source = source_name;
  map.node_count = nodes.size();
  map.edge_count = edges.size();
  map.origin_x_m = std::numeric_limits<double>::infinity();
  map.origin_y_m = std::numeric_limits<double>::infinity();
  for (const auto& [id, n] : nodes) {
    map.origin_x_m = std::min(map.origin_x_m, n.x);
    map.origin_y_m = std::min(map.origin_y_m, n.y);
  }
  const double ox = map.origin_x_m;
  const double oy = map.origin_y_m;

  std::unordered_map<EntityId, const GmlFace*> by_id;
  for (const GmlFace& f : faces) {
    if (!by_id.emplace(f.id, &f).second) {
      throw doc.error(f.element, "duplicate area id " + std::to_string(f.id));
    }
  }

  namespace prop = urn::prop;
  for (const GmlFace& f : faces) {
    std::vector<Edge> out_edges;
    std::vector<Vec2> polygon;
    out_edges.reserve(f.edges.size());
    polygon.reserve(f.edges.size());
    for (std::size_t i = 0; i < f.edges.size(); ++i) {
      const GmlDirectedEdge& de = f.edges[i];
      const GmlEdge& e = edges.at(de.edge);
      const GmlNode& a = nodes.at(de.forward ? e.first : e.second);
      const GmlNode& b = nodes.at(de.forward ? e.second : e.first);
      if (de.neighbour != 0) {
        if (de.neighbour == f.id) throw doc.error(de.element, "an area cannot be its own neighbour");
        if (!by_id.contains(de.neighbour)) {
          throw doc.error(de.element, "dangling rcr:neighbour=\"" + std::to_string(de.neighbour) +
                                          "\": no such building or road");
        }
      }
      // The kernel's ScaleConversion: (v − min) · 1000, then (int) truncation.
      const Vec2 s{(a.x - ox) * 1000, (a.y - oy) * 1000};
      const Vec2 t{(b.x - ox) * 1000, (b.y - oy) * 1000};
      polygon.push_back(s);
      out_edges.push_back(Edge{static_cast<std::int32_t>(s.x), static_cast<std::int32_t>(s.y),
                               static_cast<std::int32_t>(t.x), static_cast<std::int32_t>(t.y), de.neighbour});
      // The next edge must start where this one ends (a closed ring).
      const GmlDirectedEdge& next_de = f.edges[(i + 1) % f.edges.size()];
      const GmlEdge& next_e = edges.at(next_de.edge);
      const int next_start = next_de.forward ? next_e.first : next_e.second;
      const int this_end = de.forward ? e.second : e.first;
      if (next_start != this_end) {
        const GmlNode& ns = nodes.at(next_start);
        if (ns.x != b.x || ns.y != b.y) {
          throw doc.error(next_de.element,
                          "the face's edges do not form a closed ring (this edge does not start at "
                          "node #" +
                              std::to_string(this_end) + ")");
        }
      }
    }
    const double area_mm2 = signed_area(polygon);
    if (!(std::abs(area_mm2) > 0)) throw doc.error(f.element, "the face has zero area");
    const Vec2 c = centroid(polygon);

    Entity entity(f.id, f.building ? urn::entity::kBuilding : urn::entity::kRoad);
    entity.set(prop::kX, static_cast<std::int32_t>(c.x));
    entity.set(prop::kY, static_cast<std::int32_t>(c.y));
    entity.set(prop::kEdges, std::move(out_edges));
    if (f.building) {
      const int floors = std::min(options.max_floor, f.floors);
      const auto ground = static_cast<std::int32_t>(std::abs(area_mm2 * 0.000001));
      entity.set(prop::kFloors, floors);
      entity.set(prop::kBuildingAttributes, 0);
      entity.set(prop::kBuildingCode, std::min(options.max_building_code, f.code));
      entity.set(prop::kBuildingAreaGround, ground);
      entity.set(prop::kBuildingAreaTotal, ground * floors);
      entity.set(prop::kImportance, f.importance);
      entity.set(prop::kCapacity, 0);
      if (options.include_hidden) {
        entity.set(prop::kFieryness, 0);
        entity.set(prop::kBrokenness, 0);
      }
      map.buildings.push_back(f.id);
      map.buildings_in_file_order.push_back(f.id);
    } else {
      map.roads.push_back(f.id);
    }
    map.entities.insert(std::move(entity));
  }
  std::sort(map.buildings.begin(), map.buildings.end());
  std::sort(map.roads.begin(), map.roads.end());
  if (map.buildings.empty() && map.roads.empty())
    throw doc.error(root, "the map has no buildings and no roads");
  return map;
}

}  // namespace rcrs::map
