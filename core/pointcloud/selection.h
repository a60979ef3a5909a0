#pragma once
// Selections of cloud points (0-based indices, sorted, unique): what fix/clamp/force act on.
#include <functional>
#include <vector>

#include "core/common/types.h"

namespace ps::pointcloud {

class Cloud;

using Selection = std::vector<int>;

Selection select_sphere(const Cloud& cloud, const Vec3& center, double radius);
Selection select_box(const Cloud& cloud, const Vec3& min, const Vec3& max);
Selection select_if(const Cloud& cloud, const std::function<bool(const Vec3&, int)>& predicate);
Selection unite(const Selection& a, const Selection& b);

}  // namespace ps::pointcloud
