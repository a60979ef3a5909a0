// Text point formats read by hand: OFF vertices and XYZ/PTS lines. CGAL's readers (5.5) skip a vertex
// line they cannot parse, "inf" or "nan" say, and return success with fewer points (measured:
// tests/cli bad_inf); a point cloud reader must never shorten the data silently, so these parsers
// report the file, the line and the problem instead.
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/io/formats.h"

namespace ps::io {

namespace {

// Parses up to `max` numbers from a line (strtod: accepts nan and inf, which validation then rejects
// with the point's index). Returns how many were read before the first non-number.
int parse_numbers(const std::string& line, double* out, int max) {
  const char* s = line.c_str();
  int n = 0;
  while (n < max) {
    char* end = nullptr;
    double v = std::strtod(s, &end);
    if (end == s) break;
    out[n++] = v;
    s = end;
  }
  return n;
}

bool blank_or_comment(const std::string& line) {
  for (char c : line) {
    if (c == '#') return true;
    if (!std::isspace(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

}  // namespace

PointData read_off(const std::string& path) {
  std::ifstream in(path);
  require(bool(in), path + ": cannot be read");
  std::string line;
  int lineno = 0;
  auto next = [&]() -> bool {
    while (std::getline(in, line)) {
      ++lineno;
      if (!blank_or_comment(line)) return true;
    }
    return false;
  };
  require(next(), path + ": not a valid OFF file, or truncated (no header)");
  std::istringstream head(line);
  std::string keyword;
  head >> keyword;
  auto pos = keyword.find("OFF");
  require(pos != std::string::npos && keyword.size() == pos + 3,
          path + ": not a valid OFF file, or truncated (line 1 does not start with OFF)");
  const std::string prefix = keyword.substr(0, pos);
  require(prefix.find('4') == std::string::npos && prefix.find('n') == std::string::npos,
          path + ": 4-D and n-D OFF files are not point surfaces");
  const bool normals = prefix.find('N') != std::string::npos;
  const bool texture = prefix.find("ST") != std::string::npos;
  // Counts may follow the keyword on the same line.
  long long nv = -1, nf = 0, ne = 0;
  if (!(head >> nv >> nf >> ne)) {
    require(next(), path + ": not a valid OFF file, or truncated (no vertex count)");
    std::istringstream counts(line);
    require(bool(counts >> nv >> nf), path + ": not a valid OFF file (line " + std::to_string(lineno) +
                                          ": expected 'vertices faces edges')");
  }
  require(nv >= 0, path + ": not a valid OFF file (negative vertex count)");
  PointData d;
  // The count is the file's word: reserve what a real file could hold, the loop finds out the rest.
  const std::size_t expected = std::size_t(std::min<long long>(nv, 1 << 22));
  d.positions.reserve(expected);
  if (normals) d.normals.reserve(expected);
  const int need = 3 + (normals ? 3 : 0);
  for (long long i = 0; i < nv; ++i) {
    require(next(), path + ": not a valid OFF file, or truncated (the header promises " + std::to_string(nv) +
                        " vertices, the file holds " + std::to_string(i) + ")");
    double v[8];
    int got = parse_numbers(line, v, need + (texture ? 2 : 0));
    require(got >= need, path + ": not a valid OFF file (line " + std::to_string(lineno) + ": expected " +
                             std::to_string(need) + " numbers for vertex " + std::to_string(i + 1) + ")");
    d.positions.emplace_back(v[0], v[1], v[2]);
    if (normals) d.normals.emplace_back(v[3], v[4], v[5]);
  }
  return d;
}

PointData read_xyz(const std::string& path) {
  std::ifstream in(path);
  require(bool(in), path + ": cannot be read");
  PointData d;
  std::string line;
  int lineno = 0;
  int columns = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (blank_or_comment(line)) continue;
    double v[6];
    int got = parse_numbers(line, v, 6);
    require(got == 3 || got == 6, path + ": not a valid XYZ file (line " + std::to_string(lineno) +
                                      ": expected 'x y z [nx ny nz]')");
    if (!columns) columns = got;
    require(got == columns, path + ": not a valid XYZ file (line " + std::to_string(lineno) + " has " +
                                std::to_string(got) + " numbers, earlier lines " + std::to_string(columns) + ")");
    d.positions.emplace_back(v[0], v[1], v[2]);
    if (got == 6) d.normals.emplace_back(v[3], v[4], v[5]);
  }
  return d;
}

}  // namespace ps::io

namespace ps::io {

void write_text_points(const std::string& path, const std::string& format, const PointData& data) {
  std::ostringstream out;
  out.precision(17);
  const bool normals = !data.normals.empty();
  if (format == "off") out << (normals ? "NOFF\n" : "OFF\n") << data.positions.size() << " 0 0\n";
  for (std::size_t i = 0; i < data.positions.size(); ++i) {
    const Vec3& p = data.positions[i];
    out << p.x() << ' ' << p.y() << ' ' << p.z();
    if (normals) out << ' ' << data.normals[i].x() << ' ' << data.normals[i].y() << ' ' << data.normals[i].z();
    out << '\n';
  }
  write_text_atomically(path, out.str());
}

}  // namespace ps::io
