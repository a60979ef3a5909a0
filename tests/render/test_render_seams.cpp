// Splats at a seam: where two patches meet, θ jumps by the
// seam's translation, so the checker phase jumps too. The splats of both sides overlap by about a splat
// radius; each was textured in its own patch's coordinates and the depth test picked one or the other
// per pixel, drawing a band of mixed phases instead of one sharp line. Here a cylinder is split into two
// patches along a generator, the second patch's θ shifted by a translation that is no multiple of the
// checker size, and every pixel is compared with the ideal image: the colour of the patch the surface
// point under it belongs to (ray-cylinder intersection).
#include <gtest/gtest.h>

#include <cmath>

#include "core/pointcloud/shapes.h"
#include "core/render/render.h"
#include "render_test_util.h"

namespace ps::render {
namespace {

constexpr double kRadius = 1, kLength = 2, kChecker = 0.25;
// Patch 1 (sin φ < 0) is patch 0's coordinates shifted by a translation the checker does not repeat by.
const Vec2 kShift(0.37 * kChecker, 0.5 * kChecker);

int patch_of(double phi) { return std::sin(phi) >= 0 ? 0 : 1; }
Vec2 theta_of(double phi, double z) {
  // φ in [0, 2π) for patch 0 ... and its own range for patch 1: the seam at φ = 0 is where they differ.
  return patch_of(phi) == 0 ? Vec2(kRadius * phi, z) : Vec2(kRadius * phi, z) + kShift;
}
int parity(const Vec2& t) {
  long long k = (long long)std::floor(t.x() / kChecker) + (long long)std::floor(t.y() / kChecker);
  return int(k & 1);
}

Scene seam_scene(int n) {
  auto cloud = pointcloud::shapes::cylinder(kRadius, kLength, {n, 7});
  Scene s;
  s.points.positions = cloud.positions();
  s.points.normals = cloud.normals();
  std::vector<double> patch;
  std::vector<Vec2> theta;
  for (const auto& p : s.points.positions) {
    double phi = std::atan2(p.y(), p.x());
    patch.push_back(patch_of(phi));
    theta.push_back(theta_of(phi, p.z()));
  }
  s.points.add_scalar("patch", patch);
  io::Array a;
  a.name = "theta";
  a.components = 2;
  for (const auto& t : theta) a.values.insert(a.values.end(), {t.x(), t.y()});
  s.points.arrays.push_back(a);
  return s;
}

// The camera looks at the seam φ = 0 from +x; for each pixel, the surface point under it (front side).
struct View {
  int width = 640, height = 480;
  Vec3 eye{4, 0, 0};
  // φ and z of the surface point under pixel (x, y), false where the ray misses the cylinder.
  bool surface_point(int x, int y, double& phi, double& z) const {
    const double t = std::tan(15.0 * M_PI / 180);  // VTK's default 30° vertical view angle
    double u = (2 * (x + 0.5) / width - 1) * t * width / height, v = (1 - 2 * (y + 0.5) / height) * t;
    Vec3 d = Vec3(-1, u, v).normalized();  // forward −x, right +y, up +z
    double a = d.x() * d.x() + d.y() * d.y(), b = 2 * (eye.x() * d.x() + eye.y() * d.y()),
           c = eye.x() * eye.x() + eye.y() * eye.y() - kRadius * kRadius;
    double disc = b * b - 4 * a * c;
    if (disc < 0) return false;
    double s = (-b - std::sqrt(disc)) / (2 * a);
    Vec3 p = eye + s * d;
    if (std::abs(p.z()) > kLength / 2 - 0.05) return false;
    phi = std::atan2(p.y(), p.x());
    z = p.z();
    return true;
  }
};

ImageOptions options(const std::string& name, const std::string& color) {
  ImageOptions o;
  o.file = test::out_dir() + "/" + name;
  o.width = 640;
  o.height = 480;
  o.color = color;
  o.checker_size = kChecker;
  o.colorbar = false;
  o.background = Vec3(0, 1, 0);  // pure green: a hole shows
  o.camera.automatic = false;
  o.camera.position = View().eye;
  o.camera.focal = Vec3(0, 0, 0);
  o.camera.up = Vec3(0, 0, 1);
  return o;
}

struct BandError {
  long pixels = 0, wrong = 0, holes = 0;
  double fraction() const { return pixels ? double(wrong) / double(pixels) : 1.0; }
};

// Pixels whose surface point lies within `half` (arc length) of φ = phi0, skipping those within a pixel of
// an edge of the ideal image (checker edges and the seam line itself: the antialiasing's business).
// `cls` classifies a pixel (-1: background), `ideal` gives the class of a surface point.
template <class Cls, class Ideal>
BandError band_error(const Image& im, double phi0, double half, Cls cls, Ideal ideal) {
  View view;
  BandError e;
  for (int y = 1; y + 1 < im.height; ++y)
    for (int x = 1; x + 1 < im.width; ++x) {
      double phi, z;
      if (!view.surface_point(x, y, phi, z) || std::abs(kRadius * (phi - phi0)) > half) continue;
      int want = ideal(phi, z);
      bool edge = false;
      for (int dy = -1; dy <= 1 && !edge; ++dy)
        for (int dx = -1; dx <= 1 && !edge; ++dx) {
          double p2, z2;
          edge = !view.surface_point(x + dx, y + dy, p2, z2) || ideal(p2, z2) != want;
        }
      if (edge) continue;
      ++e.pixels;
      int got = cls(im.at(x, y));
      if (got < 0) ++e.holes;
      if (got != want) ++e.wrong;
    }
  return e;
}

int checker_class(const std::array<int, 3>& p) {
  if (p[1] > 200 && p[0] < 60 && p[2] < 60) return -1;  // the green background
  return p[0] - p[1] > 70 ? 1 : 0;                        // dark red square : light square
}
int patch_class(const std::array<int, 3>& p) {
  if (p[1] > 200 && p[0] < 60 && p[2] < 60) return -1;
  return p[2] > p[0] ? 0 : 1;  // palette: patch 0 blue, patch 1 orange
}

// 6,000 points on the cylinder: spacing 0.046, splats ~18 px wide here; the band is ±2 spacings. Measured
// (wrong pixels in the band): 9.0 % when the splats of both sides overlapped, 1.7 % with the splats clipped
// at the bisectors of the pairs across the seam; 0 away from the seam either way.
TEST(RenderSeams, CheckerboardIsSharpAcrossASeam) {
  test::no_display();
  Scene s = seam_scene(6000);
  ImageOptions o = options("seam_checker.png", "checkerboard");
  render_png(s, o);
  Image im = read_png(o.file);
  auto ideal = [](double phi, double z) { return parity(theta_of(phi, z)); };
  const double half = 2 * 0.046;
  BandError seam = band_error(im, 0.0, half, checker_class, ideal);
  // The same width away from any seam: what splats and texture get wrong anyway.
  BandError away = band_error(im, 0.6, half, checker_class, ideal);
  ASSERT_GT(seam.pixels, 5000);
  ASSERT_GT(away.pixels, 5000);
  EXPECT_EQ(seam.holes, 0) << "background shows through at the seam";
  EXPECT_LT(seam.fraction(), 0.03) << seam.wrong << " of " << seam.pixels
                                   << " pixels next to the seam show the other patch's checker (away from it: "
                                   << away.wrong << " of " << away.pixels << ")";
  EXPECT_LT(away.fraction(), 0.005);
}

// The same for colour by patch: each pixel takes the colour of the patch its surface point is in. Measured:
// 19.5 % wrong in the band with overlapping splats, 5.0 % clipped. What is left is the ownership line's
// zigzag: it follows the samples nearest the seam (a Voronoi boundary, within about 0.3 spacing of the
// seam), not the seam itself, which the renderer does not know more precisely than the samples.
TEST(RenderSeams, PatchColoursMeetInALine) {
  test::no_display();
  Scene s = seam_scene(6000);
  ImageOptions o = options("seam_patch.png", "patch");
  render_png(s, o);
  Image im = read_png(o.file);
  BandError seam = band_error(im, 0.0, 2 * 0.046, patch_class, [](double phi, double) { return patch_of(phi); });
  ASSERT_GT(seam.pixels, 5000);
  EXPECT_EQ(seam.holes, 0);
  EXPECT_LT(seam.fraction(), 0.08) << seam.wrong << " of " << seam.pixels
                                   << " pixels next to the seam have the other patch's colour";
}

}  // namespace
}  // namespace ps::render
