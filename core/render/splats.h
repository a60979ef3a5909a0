#pragma once
// Points drawn as small oriented discs (hexagons in each point's tangent plane), shaded with the point's
// normal: the surface a point cloud stands for, without reconstructing a mesh. Built as ordinary
// polygons so the standard VTK mapper shades, depth-sorts and multisamples them.
#include <vector>

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include "core/common/types.h"
#include "core/render/field.h"
#include "core/render/seam_sides.h"

class vtkPolyData;

namespace ps::render {

// Distance from each point to its k-th nearest other point (nanoflann kd-tree, queries on up to 4
// threads; coincident points count). The last result is cached by a fingerprint of the positions.
std::vector<double> kth_neighbour_distance(const Points& points, int k);

// The k nearest other points of every point, row-major (n × k; -1 where fewer exist).
std::vector<int> nearest_neighbours(const Points& points, int k);

// Polygons: one regular `sides`-gon (circumradius radii[i]) per point, in the plane normal to normals[i] (or to
// `fallback_normal` when normals is empty), with the point's colour and normal on its vertices. Cell i is
// point i's splat. With `seams`, the splat of a point with neighbours across a seam is clipped to its side
// of the bisector plane of each such pair (convex clipping, so a splat may get more or fewer corners: cell
// i's vertices are given by the polygons' offsets, not i·sides).
vtkSmartPointer<vtkPolyData> make_splats(const Points& points, const Points& normals, const std::vector<double>& radii,
                                         const std::vector<Rgb>& colors, const Vec3& fallback_normal,
                                         int sides = 6, const SeamSides* seams = nullptr);

// First vertex of every cell of `splats` and one past the last (n + 1 entries).
std::vector<vtkIdType> splat_offsets(vtkPolyData* splats);

}  // namespace ps::render
