#pragma once
/// @file Plane geometry on area polygons: area and centroid, with the kernel's formulas.

#include <span>
#include <vector>

#include "rcrs_protocol/entity.h"

namespace rcrs::map {

/// A point in the plane (mm unless stated otherwise).
struct Vec2 {
  double x = 0;  ///< X.
  double y = 0;  ///< Y.
};

/// Signed shoelace area of a closed polygon (vertex i to i+1, last to first); positive counter-clockwise.
double signed_area(std::span<const Vec2> polygon);

/// Area centroid of a simple polygon (the standard formula, as the kernel's GIS computes it); requires area ≠
/// 0.
Vec2 centroid(std::span<const Vec2> polygon);

/// The polygon of an area: the start point of each of its edges, in edge order (mm).
std::vector<Vec2> polygon_of(std::span<const Edge> edges);

}  // namespace rcrs::map
