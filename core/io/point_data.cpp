#include "core/io/point_data.h"

#include "core/common/error.h"

namespace ps::io {

Array& PointData::add(std::string name, int components, std::vector<double> values) {
  require(components >= 1, "array '" + name + "' needs at least one component");
  require(values.size() == positions.size() * std::size_t(components),
          "array '" + name + "' has " + std::to_string(values.size()) + " values for " +
              std::to_string(positions.size()) + " points × " + std::to_string(components) + " components");
  for (Array& a : arrays)
    if (a.name == name) {
      a.components = components;
      a.values = std::move(values);
      return a;
    }
  arrays.push_back(Array{std::move(name), components, std::move(values)});
  return arrays.back();
}

Array& PointData::add_vectors(std::string name, const Points& v) {
  std::vector<double> flat;
  flat.reserve(v.size() * 3);
  for (const Vec3& x : v) flat.insert(flat.end(), {x.x(), x.y(), x.z()});
  return add(std::move(name), 3, std::move(flat));
}

const Array* PointData::find(const std::string& name) const {
  for (const Array& a : arrays)
    if (a.name == name) return &a;
  return nullptr;
}

std::vector<std::string> PointData::array_names() const {
  std::vector<std::string> n;
  for (const Array& a : arrays) n.push_back(a.name);
  return n;
}

}  // namespace ps::io
