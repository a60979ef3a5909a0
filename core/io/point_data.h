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

struct Polyline {
  std::vector<Vec3> points;
  int tag = 0;                 // what the line is: patch id of a crack, seam id, ...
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
