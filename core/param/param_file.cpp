#include "core/param/param_file.h"

#include <cstring>
#include <fstream>
#include <type_traits>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/io/vtp.h"

namespace ps::param {

namespace {
constexpr char kMagic[] = "pointshell-param\n";
constexpr std::uint32_t kVersion = 1;

struct Writer {
  std::ofstream& s;
  template <class T>
  void pod(const T& v) {
    // Plain data: numbers, fixed-size Eigen vectors and Seam (fixed-size Eigen members), stored bytewise.
    s.write(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    pod(std::uint64_t(v.size()));
    if (!v.empty()) s.write(reinterpret_cast<const char*>(v.data()), std::streamsize(sizeof(T) * v.size()));
  }
  void str(const std::string& t) {
    pod(std::uint64_t(t.size()));
    s.write(t.data(), std::streamsize(t.size()));
  }
};

struct Reader {
  std::ifstream& s;
  const std::string& path;
  void fail() const { throw Error("load_param: " + path + " is truncated or damaged"); }
  template <class T>
  T pod() {
    T v{};
    if (!s.read(reinterpret_cast<char*>(&v), sizeof(T))) fail();
    return v;
  }
  std::uint64_t count(std::uint64_t limit) {
    const auto n = pod<std::uint64_t>();
    if (n > limit) fail();
    return n;
  }
  template <class T>
  std::vector<T> vec(std::uint64_t limit) {
    std::vector<T> v(count(limit));
    if (!v.empty() && !s.read(reinterpret_cast<char*>(v.data()), std::streamsize(sizeof(T) * v.size()))) fail();
    return v;
  }
  std::string str() {
    std::string t(count(1 << 20), '\0');
    if (!t.empty() && !s.read(t.data(), std::streamsize(t.size()))) fail();
    return t;
  }
};
}  // namespace

void save_param(const std::string& path, const Parameterization& p) {
  write_atomically(path, [&](const std::string& tmp) {
    std::ofstream f(tmp, std::ios::binary);
    require(bool(f), "save: cannot write " + path);
    Writer w{f};
    f.write(kMagic, std::streamsize(std::strlen(kMagic)));
    w.pod(kVersion);
    w.pod(p.fingerprint);
    w.pod(std::uint64_t(p.theta.size()));
    w.pod(std::int32_t(p.genus));
    w.pod(std::int32_t(p.boundaries));
    w.pod(std::int32_t(p.forms));
    w.pod(std::int32_t(p.k));
    w.str(p.laplacian);
    w.vec(p.theta);
    w.vec(p.patch);
    w.vec(p.lambda);
    w.vec(p.distortion);
    w.pod(p.distortion_mean);
    w.pod(p.distortion_p95);
    w.pod(p.distortion_max);
    w.vec(p.zeros);
    w.vec(p.omega1);
    w.vec(p.omega2);
    w.vec(p.periods);
    w.vec(p.combination);
    w.pod(std::uint64_t(p.basis.size()));
    for (const auto& b : p.basis) w.vec(b);
    w.pod(std::uint64_t(p.patches.size()));
    for (const Patch& q : p.patches) {
      w.pod(q.domain.min());
      w.pod(q.domain.max());
      w.vec(q.points);
      w.str(q.kind);
    }
    w.vec(p.seams);
    w.pod(p.seconds);
    w.pod(std::uint64_t(p.stage_seconds.size()));
    for (const auto& [name, t] : p.stage_seconds) {
      w.str(name);
      w.pod(t);
    }
    f.write(kMagic, std::streamsize(std::strlen(kMagic)));  // trailer: detects truncation
    require(bool(f), "save: writing " + path + " failed");
  });
}

Parameterization load_param(const std::string& path, const pointcloud::Cloud& cloud) {
  std::ifstream f(path, std::ios::binary);
  require(bool(f), "load_param: cannot open " + path);
  char magic[sizeof(kMagic) - 1];
  if (!f.read(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof magic) != 0)
    throw Error("load_param: " + path + " is not a pointshell parameterization file");
  Reader r{f, path};
  const auto version = r.pod<std::uint32_t>();
  require(version == kVersion, "load_param: " + path + " has format version " + std::to_string(version) +
                                   ", this build reads version " + std::to_string(kVersion) + "; parameterize again");
  Parameterization p;
  p.fingerprint = r.pod<std::uint64_t>();
  const auto n = r.pod<std::uint64_t>();
  require(n == cloud.size() && p.fingerprint == cloud.fingerprint(),
          "load_param: " + path + " was computed for another cloud (" + std::to_string(n) + " points, fingerprint " +
              std::to_string(p.fingerprint) + "; this cloud has " + std::to_string(cloud.size()) + " points, fingerprint " +
              std::to_string(cloud.fingerprint()) + "); parameterize this cloud instead");
  const std::uint64_t N = n, small = 1 << 16;
  p.genus = r.pod<std::int32_t>();
  p.boundaries = r.pod<std::int32_t>();
  p.forms = r.pod<std::int32_t>();
  p.k = r.pod<std::int32_t>();
  p.laplacian = r.str();
  p.theta = r.vec<Vec2>(N);
  p.patch = r.vec<int>(N);
  p.lambda = r.vec<double>(N);
  p.distortion = r.vec<double>(N);
  p.distortion_mean = r.pod<double>();
  p.distortion_p95 = r.pod<double>();
  p.distortion_max = r.pod<double>();
  p.zeros = r.vec<int>(N);
  p.omega1 = r.vec<Vec3>(N);
  p.omega2 = r.vec<Vec3>(N);
  p.periods = r.vec<std::array<double, 2>>(small);
  p.combination = r.vec<double>(small);
  p.basis.resize(r.count(small));
  for (auto& b : p.basis) b = r.vec<Vec3>(N);
  p.patches.resize(r.count(N));
  for (Patch& q : p.patches) {
    const Vec2 lo = r.pod<Vec2>(), hi = r.pod<Vec2>();
    q.domain = Eigen::AlignedBox2d(lo, hi);
    q.points = r.vec<int>(N);
    q.kind = r.str();
  }
  p.seams = r.vec<Seam>(small);
  p.seconds = r.pod<double>();
  p.stage_seconds.resize(r.count(small));
  for (auto& [name, t] : p.stage_seconds) {
    name = r.str();
    t = r.pod<double>();
  }
  if (!f.read(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof magic) != 0) r.fail();
  require(p.theta.size() == N && p.patch.size() == N && p.lambda.size() == N, "load_param: " + path + " is incomplete");
  for (int z : p.zeros) require(z >= 0 && std::uint64_t(z) < N, "load_param: " + path + " is damaged (zero index)");
  for (int q : p.patch) require(q >= 0 && std::size_t(q) < p.patches.size(), "load_param: " + path + " is damaged (patch index)");
  return p;
}

io::PointData param_point_data(const pointcloud::Cloud& cloud, const Parameterization& p) {
  require(p.theta.size() == cloud.size(), "export: the parameterization belongs to another cloud");
  io::PointData d;
  d.positions = cloud.positions();
  d.normals = cloud.normals();
  std::vector<double> theta;
  theta.reserve(2 * p.theta.size());
  for (const Vec2& t : p.theta) theta.push_back(t.x()), theta.push_back(t.y());
  d.add("theta", 2, theta);
  d.add_scalar("patch", std::vector<double>(p.patch.begin(), p.patch.end()));
  d.add_scalar("lambda", p.lambda);
  if (!p.distortion.empty()) d.add_scalar("distortion", p.distortion);
  if (!p.omega1.empty()) d.add_vectors("omega1", p.omega1);
  if (!p.omega2.empty()) d.add_vectors("omega2", p.omega2);
  for (std::size_t b = 0; b < p.basis.size(); ++b) d.add_vectors("form" + std::to_string(b + 1), p.basis[b]);
  std::vector<double> zero(cloud.size(), 0.0);
  for (int z : p.zeros) zero[std::size_t(z)] = 1;
  d.add_scalar("zero", zero);
  return d;
}

void export_param(const std::string& path, const pointcloud::Cloud& cloud, const Parameterization& p) {
  io::write_vtp(path, param_point_data(cloud, p));
}

}  // namespace ps::param
