#include "core/param/param_file.h"

#include <cstring>
#include <fstream>
#include <iterator>
#include <type_traits>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/io/vtp.h"

namespace ps::param {

namespace {
constexpr char kMagic[] = "pointshell-param\n";
constexpr std::uint32_t kVersion = 1;

// Save and load visit the same field list (fields() below) with a Writer or a Reader, so the two
// directions cannot drift apart. Numbers, fixed-size Eigen vectors and Seam (fixed-size Eigen members)
// are stored bytewise; vectors as a count and their elements; a Reader checks each count against a limit.
struct Writer {
  std::string& s;
  template <class T>
  void pod(const T& v) {
    s.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void vec(const std::vector<T>& v, std::uint64_t /*limit*/) {
    pod(std::uint64_t(v.size()));
    if (!v.empty()) s.append(reinterpret_cast<const char*>(v.data()), sizeof(T) * v.size());
  }
  template <class T>
  void size(const std::vector<T>& v, std::uint64_t /*limit*/) {
    pod(std::uint64_t(v.size()));
  }
  void str(const std::string& t) {
    pod(std::uint64_t(t.size()));
    s += t;
  }
};

struct Reader {
  const std::string& s;
  const std::string& what;  // "<path>" or the in-memory source's name, for messages
  std::size_t at = 0;
  [[noreturn]] void fail() const { throw Error("load_param: " + what + " is truncated or damaged"); }
  void bytes(void* out, std::size_t n) {
    if (s.size() - at < n) fail();
    if (n > 0) std::memcpy(out, s.data() + at, n);
    at += n;
  }
  template <class T>
  void pod(T& v) {
    bytes(&v, sizeof(T));
  }
  template <class T>
  T pod() {
    T v{};
    pod(v);
    return v;
  }
  std::uint64_t count(std::uint64_t limit) {
    const auto n = pod<std::uint64_t>();
    if (n > limit) fail();
    return n;
  }
  template <class T>
  void vec(std::vector<T>& v, std::uint64_t limit) {
    const std::uint64_t n = count(limit);
    if (n * sizeof(T) > s.size() - at) fail();
    v.resize(n);
    bytes(v.data(), sizeof(T) * v.size());
  }
  template <class T>
  void size(std::vector<T>& v, std::uint64_t limit) {
    v.resize(count(limit));
  }
  void str(std::string& t) {
    t.assign(count(1 << 20), '\0');
    bytes(t.data(), t.size());
  }
};

// Everything after the header (magic, version, fingerprint, point count N), in file order. P is
// Parameterization (load) or const Parameterization (save).
template <class IO, class P>
void fields(IO& io, P& p, std::uint64_t N) {
  static_assert(sizeof(int) == 4, "the file stores int fields as 32 bits");
  const std::uint64_t small = 1 << 16;
  io.pod(p.genus);
  io.pod(p.boundaries);
  io.pod(p.forms);
  io.pod(p.k);
  io.str(p.laplacian);
  io.vec(p.theta, N);
  io.vec(p.patch, N);
  io.vec(p.lambda, N);
  io.vec(p.distortion, N);
  io.pod(p.distortion_mean);
  io.pod(p.distortion_p95);
  io.pod(p.distortion_max);
  io.vec(p.zeros, N);
  io.vec(p.omega1, N);
  io.vec(p.omega2, N);
  io.vec(p.periods, small);
  io.vec(p.combination, small);
  io.size(p.basis, small);
  for (auto& b : p.basis) io.vec(b, N);
  io.size(p.patches, N);
  for (auto& q : p.patches) {
    Vec2 lo = q.domain.min(), hi = q.domain.max();
    io.pod(lo);
    io.pod(hi);
    if constexpr (!std::is_const_v<P>) q.domain = Eigen::AlignedBox2d(lo, hi);
    io.vec(q.points, N);
    io.str(q.kind);
  }
  io.vec(p.seams, small);
  io.pod(p.seconds);
  io.size(p.stage_seconds, small);
  for (auto& [name, t] : p.stage_seconds) {
    io.str(name);
    io.pod(t);
  }
}
}  // namespace

// The file's bytes and the in-memory form (param_bytes) are the same: magic, version, fingerprint, point
// count, fields(), magic again (the trailer detects truncation).
std::string param_bytes(const Parameterization& p) {
  std::string bytes(kMagic);
  Writer w{bytes};
  w.pod(kVersion);
  w.pod(p.fingerprint);
  w.pod(std::uint64_t(p.theta.size()));
  fields(w, p, p.theta.size());
  bytes += kMagic;
  return bytes;
}

Parameterization param_from_bytes(const std::string& bytes, const pointcloud::Cloud& cloud, const std::string& what) {
  const std::size_t m = std::strlen(kMagic);
  if (bytes.compare(0, m, kMagic) != 0)
    throw Error("load_param: " + what + " is not a pointshell parameterization file");
  Reader r{bytes, what, m};
  const auto version = r.pod<std::uint32_t>();
  require(version == kVersion, "load_param: " + what + " has format version " + std::to_string(version) +
                                   ", this build reads version " + std::to_string(kVersion) + "; parameterize again");
  Parameterization p;
  p.fingerprint = r.pod<std::uint64_t>();
  const auto n = r.pod<std::uint64_t>();
  require(n == cloud.size() && p.fingerprint == cloud.fingerprint(),
          "load_param: " + what + " was computed for another cloud (" + std::to_string(n) + " points, fingerprint " +
              std::to_string(p.fingerprint) + "; this cloud has " + std::to_string(cloud.size()) + " points, fingerprint " +
              std::to_string(cloud.fingerprint()) + "); parameterize this cloud instead");
  const std::uint64_t N = n;
  fields(r, p, N);
  if (bytes.size() - r.at != m || bytes.compare(r.at, m, kMagic) != 0) r.fail();
  require(p.theta.size() == N && p.patch.size() == N && p.lambda.size() == N, "load_param: " + what + " is incomplete");
  for (int z : p.zeros) require(z >= 0 && std::uint64_t(z) < N, "load_param: " + what + " is damaged (zero index)");
  for (int q : p.patch) require(q >= 0 && std::size_t(q) < p.patches.size(), "load_param: " + what + " is damaged (patch index)");
  return p;
}

void save_param(const std::string& path, const Parameterization& p) {
  const std::string bytes = param_bytes(p);
  write_atomically(path, [&](const std::string& tmp) {
    std::ofstream f(tmp, std::ios::binary);
    require(bool(f), "save: cannot write " + path);
    f.write(bytes.data(), std::streamsize(bytes.size()));
    f.close();
    require(bool(f), "save: writing " + path + " failed");
  });
}

Parameterization load_param(const std::string& path, const pointcloud::Cloud& cloud) {
  std::ifstream f(path, std::ios::binary);
  require(bool(f), "load_param: cannot open " + path);
  const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  return param_from_bytes(bytes, cloud, path);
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
