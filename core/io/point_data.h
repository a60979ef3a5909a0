#pragma once
// The exchange format between stages and the outside world: a set of points with named per-point
// arrays and optional polylines. Exports (.vtp) and the renderer both take it, so neither depends on
// the stage that produced the data.
#include <string>
#include <vector>

#include "core/common/types.h"

namespace ps::io {

struct Array {
  std::string name;
  int components = 1;          // 1 (scalar), 2, 3 (vector) or 9 (3×3 tensor, row-major)
  std::vector<double> values;  // size() == points × components
  double at(std::size_t point, int c = 0) const { return values[point * std::size_t(components) + c]; }
};

// What a polyline is, written as the cell array "line_kind" when any line has one (ParaView: threshold on it).
namespace line_kind {
constexpr int plain = 0, support = 1, patch = 2, seam = 3, crack = 4;
}

struct Polyline {
  std::vector<Vec3> points;
  int tag = 0;                 // which one: node number of a support, patch of a crack, seam id, ...
  int kind = line_kind::plain;
};

struct PointData {
  Points positions;
  Points normals;              // empty, or one per position
  std::vector<Array> arrays;
  std::vector<Polyline> lines;

  // Adds (or replaces) an array; checks its size against the positions.
  Array& add(std::string name, int components, std::vector<double> values);
  Array& add_scalar(std::string name, const std::vector<double>& values) { return add(std::move(name), 1, values); }
  Array& add_vectors(std::string name, const Points& v);
  const Array* find(const std::string& name) const;
  std::vector<std::string> array_names() const;
};

}  // namespace ps::io
