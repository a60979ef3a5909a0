// OBJ vertices read by hand: `v x y z [w | r g b]` lines are the points, `vn` lines their normals when there
// is one per vertex (a point-cloud export; normals shared by faces in another order are dropped), every
// other statement (faces, texture coordinates, groups, materials) is ignored. VTK's OBJ reader (9.1) was
// used before; it dereferences a face's out-of-range vertex index (a fuzzed `f 1 24 3` on three vertices
// crashed it), and pointshell never reads faces.
#include <cstdlib>
#include <fstream>

#include "core/common/error.h"
#include "core/io/formats.h"

namespace ps::io {

namespace {

// Parses three numbers after the keyword (more may follow: w, colours); false when there are fewer.
bool three_numbers(const char* s, Vec3& out) {
  for (int k = 0; k < 3; ++k) {
    char* end = nullptr;
    out[k] = std::strtod(s, &end);
    if (end == s) return false;
    s = end;
  }
  return true;
}

}  // namespace

PointData read_obj(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  require(bool(in), path + ": cannot be read");
  PointData d;
  Points normals;
  std::string line;
  long long lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    std::size_t at = line.find_first_not_of(" \t");
    if (at == std::string::npos || line[at] != 'v' || at + 1 >= line.size()) continue;
    const char kind = line[at + 1];
    const bool vertex = kind == ' ' || kind == '\t', normal = kind == 'n';
    if (!vertex && !normal) continue;  // vt, vp
    Vec3 v;
    if (!three_numbers(line.c_str() + at + 2, v))
      throw Error(path + ": not a valid OBJ file (line " + std::to_string(lineno) + ": a '" +
                  (vertex ? "v" : "vn") + "' line needs three numbers)");
    (vertex ? d.positions : normals).push_back(v);
  }
  require(!in.bad(), path + ": cannot be read");
  if (normals.size() == d.positions.size()) d.normals = std::move(normals);
  return d;
}

}  // namespace ps::io
