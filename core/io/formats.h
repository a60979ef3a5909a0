#pragma once
// Format back ends of read_points / write_points (internal to core/io).
#include <string>

#include "core/io/point_data.h"

namespace ps::io {

// OFF vertices and XYZ/PTS lines (hand-read: see read_text.cpp for why).
PointData read_off(const std::string& path);
PointData read_xyz(const std::string& path);
void write_text_points(const std::string& path, const std::string& format, const PointData& data);
// PLY (ascii/binary) through CGAL's point-set IO; writers for PLY, OFF and XYZ.
PointData read_with_cgal(const std::string& path, const std::string& format);
void write_with_cgal(const std::string& path, const std::string& format, const PointData& data);
// OBJ vertices (and vertex normals), read by hand (read_obj.cpp).
PointData read_obj(const std::string& path);

}  // namespace ps::io
