#pragma once
// A parameterization cache (docs/API.md: p:save(path), ps.load_param(path, c)) and the .vtp export.
//
// The cache is a small binary file: a magic line, a format version, the fingerprint of the cloud it was
// computed on (Cloud::fingerprint()) and its point count, then every field of Parameterization. Loading
// refuses a file made for another cloud (a different fingerprint or count), a truncated file and an
// unknown version, with an error saying which.
#include <string>

#include "core/io/point_data.h"
#include "core/param/parameterization.h"
#include "core/pointcloud/cloud.h"

namespace ps::param {

void save_param(const std::string& path, const Parameterization& p);
// Throws ps::Error when the file is not a parameterization cache or does not belong to `cloud`.
Parameterization load_param(const std::string& path, const pointcloud::Cloud& cloud);
// The same bytes in memory (a shell checkpoint's parameterization section, core/shell/checkpoint.h): the
// file save_param writes is param_bytes(p); param_from_bytes checks like load_param, naming `what` in errors.
std::string param_bytes(const Parameterization& p);
Parameterization param_from_bytes(const std::string& bytes, const pointcloud::Cloud& cloud, const std::string& what);

// Points with arrays theta (2 components), patch, lambda, distortion, omega1, omega2 and each basis form
// form1..formN (vectors); seams and the domain rectangles are not points and are left out.
io::PointData param_point_data(const pointcloud::Cloud& cloud, const Parameterization& p);
void export_param(const std::string& path, const pointcloud::Cloud& cloud, const Parameterization& p);

}  // namespace ps::param
