#pragma once
// Helpers shared by the render tests: output folder, pixel classification, expected-image comparison.
#include <gtest/gtest.h>

#include <cstdlib>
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
