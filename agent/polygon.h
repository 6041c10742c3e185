#pragma once
/// @file Plane geometry on area polygons: area, centroid (the kernel's formulas) and polygon distances.

#include <span>
#include <vector>

#include "rcrs_protocol/entity.h"

namespace rcrs::agent {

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

/// Smallest distance between two segments (0 when they cross or touch).
double segment_distance(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1);

/// True when `p` is strictly inside or on the boundary of the polygon (even-odd rule).
bool contains(std::span<const Vec2> polygon, Vec2 p);

/// Smallest distance between two polygons' boundaries, 0 when they overlap, touch or one contains the other.
double polygon_distance(std::span<const Vec2> a, std::span<const Vec2> b);

}  // namespace rcrs::agent
