#include "rcrs_map/polygon.h"

namespace rcrs::map {

double signed_area(std::span<const Vec2> polygon) {
  double sum = 0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& p = polygon[i];
    const Vec2& q = polygon[(i + 1) % n];
    sum += p.x * q.y - q.x * p.y;
  }
  return sum / 2;
}

Vec2 centroid(std::span<const Vec2> polygon) {
  const double area = signed_area(polygon);
  double cx = 0;
  double cy = 0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& p = polygon[i];
    const Vec2& q = polygon[(i + 1) % n];
    const double f = p.x * q.y - q.x * p.y;
    cx += (p.x + q.x) * f;
    cy += (p.y + q.y) * f;
  }
  return {cx / (6 * area), cy / (6 * area)};
}

std::vector<Vec2> polygon_of(std::span<const Edge> edges) {
  std::vector<Vec2> out;
  out.reserve(edges.size());
  for (const Edge& e : edges) out.push_back({static_cast<double>(e.start_x), static_cast<double>(e.start_y)});
  return out;
}

}  // namespace rcrs::map
