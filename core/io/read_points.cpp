#include "core/io/read_points.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <unordered_map>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/io/formats.h"
#include "core/io/vtp.h"

namespace ps::io {

const char* supported_point_formats() { return ".ply, .off, .obj, .xyz, .pts, .vtp"; }

void validate_points(const PointData& data, const std::string& source) {
  for (std::size_t i = 0; i < data.positions.size(); ++i) {
    const Vec3& p = data.positions[i];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      throw Error(source + ": point " + std::to_string(i + 1) + " has a non-finite coordinate (" +
                  std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " + std::to_string(p.z()) + ")");
  }
  if (!data.normals.empty()) {
    require(data.normals.size() == data.positions.size(),
            source + ": normals given for " + std::to_string(data.normals.size()) + " of " +
                std::to_string(data.positions.size()) + " points");
    for (std::size_t i = 0; i < data.normals.size(); ++i)
      require(data.normals[i].allFinite(), source + ": normal of point " + std::to_string(i + 1) + " is not finite");
  }
}

std::size_t merge_duplicates(PointData& data) {
  const std::size_t n = data.positions.size();
  if (n == 0) return 0;
  Vec3 lo = data.positions[0], hi = lo;
  for (const Vec3& p : data.positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double tol = kDuplicateTolerance * (hi - lo).norm();
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  auto less = [&](int a, int b) {
    const Vec3 &p = data.positions[std::size_t(a)], &q = data.positions[std::size_t(b)];
    if (p.x() != q.x()) return p.x() < q.x();
    if (p.y() != q.y()) return p.y() < q.y();
    if (p.z() != q.z()) return p.z() < q.z();
    return a < b;
  };
  std::sort(order.begin(), order.end(), less);
  // In x order, a kept point drops the later points within tol of it (they lie within tol in x).
  std::vector<char> drop(n, 0);
  std::size_t dropped = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t a = std::size_t(order[k]);
    if (drop[a]) continue;
    const Vec3& p = data.positions[a];
    for (std::size_t j = k + 1; j < n && data.positions[std::size_t(order[j])].x() - p.x() <= tol; ++j) {
      const std::size_t b = std::size_t(order[j]);
      if (!drop[b] && (data.positions[b] - p).norm() <= tol) {
        // The one earlier in the file is kept.
        drop[std::max(a, b)] = 1;
        ++dropped;
        if (b < a) break;
      }
    }
  }
  if (!dropped) return 0;
  PointData out;
  for (std::size_t i = 0; i < n; ++i) {
    if (drop[i]) continue;
    out.positions.push_back(data.positions[i]);
    if (!data.normals.empty()) out.normals.push_back(data.normals[i]);
  }
  // Per-point arrays follow the kept points.
  for (const Array& a : data.arrays) {
    std::vector<double> v;
    for (std::size_t i = 0; i < n; ++i)
      if (!drop[i]) v.insert(v.end(), a.values.begin() + std::ptrdiff_t(i * a.components),
                             a.values.begin() + std::ptrdiff_t((i + 1) * a.components));
    out.add(a.name, a.components, std::move(v));
  }
  out.lines = std::move(data.lines);
  data = std::move(out);
  return dropped;
}

ReadResult read_points(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  require(!path.empty(), "empty file name");
  require(fs::exists(path, ec), path + ": no such file");
  require(!fs::is_directory(path, ec), path + ": is a directory, not a point file");
  {
    std::ifstream probe(path, std::ios::binary);
    require(bool(probe), path + ": cannot be read (permission denied?)");
  }
  require(fs::file_size(path, ec) > 0, path + ": the file is empty");

  ReadResult r;
  r.format = file_extension(path);
  if (r.format == "pts") r.format = "xyz";
  if (r.format == "ply")
    r.data = read_with_cgal(path, r.format);
  else if (r.format == "off")
    r.data = read_off(path);
  else if (r.format == "xyz")
    r.data = read_xyz(path);
  else if (r.format == "obj")
    r.data = read_obj(path);
  else if (r.format == "vtp")
    r.data = read_vtp(path);
  else
    throw Error(path + ": unknown point format '" + (r.format.empty() ? std::string("(no extension)") : r.format) +
                "', expected one of: " + supported_point_formats());

  require(!r.data.positions.empty(), path + ": the file holds no points");
  validate_points(r.data, path);
  r.duplicates_merged = merge_duplicates(r.data);
  return r;
}

void write_points(const std::string& path, const PointData& data) {
  std::string ext = file_extension(path);
  if (ext == "vtp") return write_vtp(path, data);
  if (ext == "ply") return write_with_cgal(path, ext, data);
  if (ext == "xyz" || ext == "pts" || ext == "off") return write_text_points(path, ext == "off" ? "off" : "xyz", data);
  throw Error(path + ": cannot save points as '" + ext + "', expected one of: .ply, .xyz, .pts, .off, .vtp");
}

}  // namespace ps::io
