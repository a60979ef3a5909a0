#pragma once
// Small vocabulary types shared by every stage.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace ps {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Points = std::vector<Vec3>;

}  // namespace ps
