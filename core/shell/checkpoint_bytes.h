#pragma once
// The byte encoding of checkpoint sections (checkpoint.h), shared by core/shell and the stages that store a
// section of their own (core/fracture's cracks, tag kCrackSection): little-endian values of this machine
// (a checkpoint is for resuming on the machine and build that wrote it), counts as u64.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/error.h"
#include "core/common/types.h"

namespace ps::shell {

struct CheckpointWriter {
  std::string b;
  template <class T>
  void pod(const T& v) {
    b.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void u64(std::uint64_t v) { pod(v); }
  void i32(int v) { pod(std::int32_t(v)); }
  void f64(double v) { pod(v); }
  void vec2(const Vec2& v) { f64(v.x()), f64(v.y()); }
  void vec3(const Vec3& v) { f64(v.x()), f64(v.y()), f64(v.z()); }
  void str(const std::string& s) {
    u64(s.size());
    b += s;
  }
  void ints(const std::vector<int>& v) {
    u64(v.size());
    for (int x : v) i32(x);
  }
  void doubles(const double* p, std::size_t n) {
    u64(n);
    b.append(reinterpret_cast<const char*>(p), n * sizeof(double));
  }
  void section(std::uint32_t tag, const CheckpointWriter& payload) {
    pod(tag);
    u64(payload.b.size());
    b += payload.b;
  }
};

// Reads a section's payload; every read past its end, and every count larger than the bytes left, is a
// ps::Error "<what> is damaged (<why>)" (what names the file and section, e.g. "restore: run.ckpt section NODE").
struct CheckpointReader {
  const char* p;
  std::size_t n, at = 0;
  std::string what;
  [[noreturn]] void fail(const std::string& why) const { throw Error(what + " is damaged (" + why + ")"); }
  template <class T>
  T pod() {
    if (n - at < sizeof(T)) fail("it ends early");
    T v;
    std::memcpy(&v, p + at, sizeof(T));
    at += sizeof(T);
    return v;
  }
  std::uint64_t u64() { return pod<std::uint64_t>(); }
  int i32() { return int(pod<std::int32_t>()); }
  double f64() { return pod<double>(); }
  Vec2 vec2() {
    const double x = f64(), y = f64();
    return Vec2(x, y);
  }
  Vec3 vec3() {
    const double x = f64(), y = f64(), z = f64();
    return Vec3(x, y, z);
  }
  // A count of elements of `element` bytes each that must fit in the bytes left.
  std::uint64_t count(std::size_t element) {
    const std::uint64_t c = u64();
    if (element > 0 && c > (n - at) / element) fail("a count larger than the data");
    return c;
  }
  std::string str() {
    const std::uint64_t c = count(1);
    std::string s(p + at, std::size_t(c));
    at += std::size_t(c);
    return s;
  }
  std::vector<int> ints() {
    std::vector<int> v(std::size_t(count(4)));
    for (int& x : v) x = i32();
    return v;
  }
  Eigen::VectorXd doubles() {
    Eigen::VectorXd v(Eigen::Index(count(8)));
    if (v.size() > 0) std::memcpy(v.data(), p + at, std::size_t(v.size()) * sizeof(double));
    at += std::size_t(v.size()) * sizeof(double);
    return v;
  }
  std::vector<double> double_list() {
    const Eigen::VectorXd v = doubles();
    return std::vector<double>(v.data(), v.data() + v.size());
  }
  // An int that must lie in [lo, hi] (enums).
  int checked(int lo, int hi, const char* name) {
    const int v = i32();
    if (v < lo || v > hi) fail(std::string("invalid ") + name + " " + std::to_string(v));
    return v;
  }
  void done() const {
    if (at != n) fail("unexpected data at the end of the section");
  }
};

}  // namespace ps::shell
