#pragma once
// VTK XML PolyData (.vtp), the format ParaView opens: points as vertices, normals, named point arrays,
// polylines. Written atomically (binary, zlib-compressed, appended).
#include <string>

#include "core/io/point_data.h"

namespace ps::io {

void write_vtp(const std::string& path, const PointData& data);
PointData read_vtp(const std::string& path);

}  // namespace ps::io
