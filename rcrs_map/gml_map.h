#pragma once
/// @file Reading an RCRS GML map into the entity table exactly as the kernel sends it in KAConnectOK.
///
/// The kernel's GIS (checked against the capture's KAConnectOK of the test map, every road and building):
/// - coordinates: (x − min x) · 1000 and (y − min y) · 1000 in double, min over all GML nodes, then truncated
///   to int mm; edges in the face's order, each from its directed start to its end, neighbour 0 for a wall;
/// - X/Y: the area centroid of the face polygon (the edges' start points, untruncated mm), truncated;
/// - BUILDING_AREA_GROUND: |polygon area| in m², truncated; BUILDING_AREA_TOTAL = ground × FLOORS;
/// - FLOORS = min(gis.map.max-floor (3), rcr:floors); BUILDING_CODE = min(2, rcr:buildingcode);
///   BUILDING_ATTRIBUTES 0, CAPACITY 0, IMPORTANCE = rcr:importance.
/// (With `gis.map.floor-placement.random` / `building-code-placement.random`, as in the stock test config,
/// the kernel draws FLOORS and BUILDING_CODE from its random generator instead; an importer cannot know
/// them.)

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "rcrs_protocol/entity.h"

namespace rcrs::map {

/// Settings of the import that the kernel takes from its config.
struct GmlImportOptions {
  int max_floor = 3;          ///< gis.map.max-floor: FLOORS is clamped to it.
  int max_building_code = 2;  ///< gis.map.max-building-code: BUILDING_CODE is clamped to it.
  bool include_hidden =
      false;  ///< Also set FIERYNESS 0 and BROKENNESS 0 (the GIS sets them, KAConnectOK hides them).
};

/// A map read from GML: the areas as kernel entities, plus what the reader learnt on the way.
struct GmlMap {
  std::string source;               ///< The file path (or source name) it was read from.
  EntityTable entities;             ///< Roads (4354) and buildings (4356), as KAConnectOK holds them.
  std::vector<EntityId> buildings;  ///< Building ids, ascending.
  std::vector<EntityId>
      buildings_in_file_order;      ///< Building ids as the file lists them (the real GIS's draws follow it).
  std::vector<EntityId> roads;      ///< Road ids, ascending.
  double origin_x_m = 0;            ///< Minimum node X in metres (the kernel's origin).
  double origin_y_m = 0;            ///< Minimum node Y in metres.
  std::size_t node_count = 0;       ///< Number of gml:Node elements.
  std::size_t edge_count = 0;       ///< Number of gml:Edge elements.
};

/// Reads a GML map file; throws MapError naming the file and element when it is missing or broken.
GmlMap load_gml_map(const std::filesystem::path& file, const GmlImportOptions& options = {});

/// Parses GML text; `source_name` is used in error messages. Throws MapError.
GmlMap parse_gml_map(std::string_view xml, const std::string& source_name,
                     const GmlImportOptions& options = {});

/// Reads a whole file into a string; throws MapError naming the file when it cannot be read.
std::string read_text_file(const std::filesystem::path& file);

}  // namespace rcrs::map
