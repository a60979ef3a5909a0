#pragma once
// Reading point clouds from files: PLY (ascii and binary), OFF, OBJ, XYZ/PTS ("x y z [nx ny nz]"), VTP.
// Faces are ignored (pointshell never uses a model's triangles); normals are kept when present.
// Every failure is a ps::Error naming the file and the problem: missing, unreadable, empty, unknown
// format, truncated, non-finite coordinates. Duplicate points (to 1e-12 of the size) are merged and counted.
#include <string>

#include "core/io/point_data.h"

namespace ps::io {

struct ReadResult {
  PointData data;              // positions and (if the file has them) normals
  std::size_t duplicates_merged = 0;
  std::string format;          // "ply", "off", "obj", "xyz", "vtp"
};

ReadResult read_points(const std::string& path);

// The formats read_points understands, by file extension.
const char* supported_point_formats();

// Used by read_points and by writers that take user data: throws naming `source` if a coordinate is
// NaN or infinite, or if normals are given for some points only.
void validate_points(const PointData& data, const std::string& source);
// Points closer than this fraction of the bounding box's diagonal are one point: a scanner's double hits,
// apart by roundoff, would otherwise weigh twice in every fit (a plate with a tenth of its points doubled
// 1e-13 apart bent 7 % less).
constexpr double kDuplicateTolerance = 1e-12;
// Merges coincident points (exactly, or within kDuplicateTolerance; the first in the file is kept, with its
// normal and arrays); returns how many were removed.
std::size_t merge_duplicates(PointData& data);

// Writers for Cloud:save: .ply (binary), .xyz (ascii, with normals), .vtp (with arrays). Atomic.
void write_points(const std::string& path, const PointData& data);

}  // namespace ps::io
