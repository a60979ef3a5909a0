#pragma once
// Helpers shared by the render tests: output folder, pixel classification, expected-image comparison.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <vector>
#include <filesystem>
#include <string>

#include "core/render/field.h"
#include "core/render/image.h"

namespace ps::render::test {

// Where tests write images (the build tree, per test binary).
inline std::string out_dir() {
  std::string d = std::filesystem::current_path().string() + "/render-test-out";
  std::filesystem::create_directories(d);
  return d;
}

// Tests run with no display, as in CI (ctest also sets DISPLAY to empty).
inline void no_display() { unsetenv("DISPLAY"); }

inline int channel(double c) { return int(std::lround(255 * c)); }

// |pixel - colour| <= tol in every channel.
inline bool near(const std::array<int, 3>& p, const Rgb& c, int tol) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(p[std::size_t(k)] - channel(c[std::size_t(k)])) > tol) return false;
  return true;
}

// Count of pixels in [x0, x1) × [y0, y1) satisfying pred.
template <class Pred>
long count_pixels(const Image& im, int x0, int y0, int x1, int y1, Pred pred) {
  long n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      if (pred(im.at(x, y))) ++n;
  return n;
}

// The checkerboard of a domain view, measured in the image: the patch outline's extent (the darkest
// pixels below the title) and the median lengths of the runs of equal checker colour along rows (h) and
// columns (v), ignoring runs cut by the domain's edge and pixels of neither checker colour.
struct CheckerMeasure {
  int left = 0, right = 0, top = 0, bottom = 0;  // outline extent in pixels
  double h = 0, v = 0;                           // median run lengths: a square's width and height
  std::size_t h_runs = 0, v_runs = 0;
};

inline CheckerMeasure measure_checkerboard(const Image& im) {
  CheckerMeasure m;
  m.left = im.width, m.top = im.height;
  for (int y = im.height / 8; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      auto p = im.at(x, y);
      if (p[0] < 70 && p[1] < 70 && p[2] < 70)
        m.left = std::min(m.left, x), m.right = std::max(m.right, x), m.top = std::min(m.top, y),
        m.bottom = std::max(m.bottom, y);
    }
  auto runs = [&](bool horizontal, int fixed, int from, int to, std::vector<int>& out) {
    auto cls = [&](int i) {
      auto p = horizontal ? im.at(i, fixed) : im.at(fixed, i);
      if (p[0] > 200 && p[1] > 200 && p[2] > 190 && p[0] < 250) return 0;  // light square (0.94 0.94 0.92)
      if (p[0] > 170 && p[1] < 80 && p[2] < 80) return 1;                    // dark square (0.80 0.16 0.14)
      return -1;
    };
    std::vector<int> line;
    int cur = -2, len = 0;
    for (int i = from; i < to; ++i) {
      int c = cls(i);
      if (c < 0) continue;  // a splat edge or outline: neither colour, skip
      if (c == cur) {
        ++len;
      } else {
        if (cur >= 0) line.push_back(len);
        cur = c;
        len = 1;
      }
    }
    // The first run is cut by the edge; the last one was never pushed.
    if (line.size() >= 2) out.insert(out.end(), line.begin() + 1, line.end());
  };
  std::vector<int> h, v;
  for (int y = m.top + 20; y < m.bottom - 20; y += 7) runs(true, y, m.left, m.right, h);
  for (int x = m.left + 20; x < m.right - 20; x += 7) runs(false, x, m.top, m.bottom, v);
  auto median = [](std::vector<int> r) {
    std::sort(r.begin(), r.end());
    return r.empty() ? 0.0 : double(r[r.size() / 2]);
  };
  m.h = median(h), m.v = median(v), m.h_runs = h.size(), m.v_runs = v.size();
  return m;
}

// Compares with the expected image in tests/render/data/<name>; on mismatch writes the actual image and
// a difference image next to the test's output and fails with the statistics. Tolerances: mean channel
// difference and fraction of pixels off by more than 48 levels (antialiasing and font hinting differ a
// little between Mesa builds; a wrong camera, colour map or missing colour bar is far outside).
inline void expect_matches_reference(const Image& actual, const std::string& name, double max_mean = 4.0,
                                     double max_differing = 0.03) {
  std::string expected_path = std::string(POINTSHELL_SOURCE_DIR) + "/tests/render/data/" + name;
  Image expected = read_png(expected_path);
  ASSERT_EQ(expected.width, actual.width);
  ASSERT_EQ(expected.height, actual.height);
  ImageDifference d = compare_images(actual, expected, 48);
  if (d.mean_abs > max_mean || d.differing > max_differing) {
    std::string base = out_dir() + "/" + name.substr(0, name.size() - 4);
    write_png(base + ".actual.png", actual);
    write_png(base + ".diff.png", difference_image(actual, expected));
    ADD_FAILURE() << name << ": mean difference " << d.mean_abs << " (max " << max_mean << "), " << 100 * d.differing
                  << " % of pixels differ (max " << 100 * max_differing << " %); wrote " << base
                  << ".actual.png and .diff.png";
  }
}

}  // namespace ps::render::test
