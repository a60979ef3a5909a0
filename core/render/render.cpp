#include "core/render/render.h"

#include <Eigen/Eigenvalues>

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkArrowSource.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkGlyph3D.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTexture.h>
#include <vtkFloatArray.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/log.h"
#include "core/render/gl_context.h"
#include "core/render/seam_sides.h"
#include "core/render/splats.h"

namespace ps::render {

namespace {

constexpr double kSplatFactor = 1.0;
constexpr double kHexagonPixels = 8;  // splat radius on screen from which splats are hexagons  // splat radius / 4th-neighbour distance (see Scene::splat_radius)
const Rgb kPink = {1.0, 0.41, 0.71};
const Rgb kBlue = {0.10, 0.25, 0.95};

bool finite(const Vec3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

Eigen::AlignedBox3d bounds_of(const Scene& scene) {
  Eigen::AlignedBox3d box;
  for (const auto& p : scene.points.positions) box.extend(p);
  for (const auto& p : scene.nodes) box.extend(p);
  for (const auto& r : scene.patch_rects) {
    box.extend(Vec3(r.min().x(), r.min().y(), 0));
    box.extend(Vec3(r.max().x(), r.max().y(), 0));
  }
  return box;
}

vtkSmartPointer<vtkActor> actor_of(vtkPolyData* poly, bool shaded) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  mapper->SetColorModeToDirectScalars();
  mapper->ScalarVisibilityOn();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  auto* prop = actor->GetProperty();
  if (shaded) {
    prop->SetAmbient(0.18);
    prop->SetDiffuse(0.82);
    prop->SetSpecular(0.12);
    prop->SetSpecularPower(24);
  } else {
    prop->LightingOff();  // the domain is a flat map: true colours
  }
  return actor;
}

// θ at every splat vertex, for textures that resolve detail finer than a splat. Domain view: the vertex
// positions themselves. Surface view: θ_i + G_i·(v − p_i), with G_i the least-squares gradient of θ in
// point i's tangent plane from its nearest neighbours (nb, k per point), leaving out the neighbours across a
// seam (another patch, or a jump of θ well above the local rate: seam_sides.h). Without normals the points'
// own θ is used.
std::vector<Vec2> vertex_theta(vtkPolyData* splats, const Scene& scene, const std::vector<int>& nb, int k,
                               const SeamSides& seams) {
  const auto& d = scene.points;
  const std::size_t n = d.positions.size();
  std::vector<Vec2> out(std::size_t(splats->GetNumberOfPoints()));
  if (scene.view == View::domain) {
    for (vtkIdType i = 0; i < splats->GetNumberOfPoints(); ++i) {
      double p[3];
      splats->GetPoint(i, p);
      out[std::size_t(i)] = Vec2(p[0], p[1]);
    }
    return out;
  }
  const io::Array* th = d.find("theta");
  auto theta = [&](std::size_t i) { return Vec2(th->at(i, 0), th->at(i, 1)); };
  const std::vector<vtkIdType> offsets = splat_offsets(splats);
  const bool gradient = !d.normals.empty() && !nb.empty();
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Matrix2d G = Eigen::Matrix2d::Zero();
    Vec3 t1 = Vec3::Zero(), t2 = Vec3::Zero();
    if (gradient) {
      Vec3 nn = d.normals[i].normalized();
      Vec3 a = std::abs(nn.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
      t1 = nn.cross(a).normalized();
      t2 = nn.cross(t1);
      Eigen::Matrix2d AtA = Eigen::Matrix2d::Zero(), AtB = Eigen::Matrix2d::Zero();
      int used = 0;
      for (int j = 0; j < k; ++j) {
        int q = nb[i * std::size_t(k) + std::size_t(j)];
        if (q < 0) continue;
        if (!seams.empty() && std::binary_search(seams.first(i), seams.last(i), q)) continue;  // across a seam
        Vec3 dv = d.positions[std::size_t(q)] - d.positions[i];
        Vec2 a2(dv.dot(t1), dv.dot(t2));
        Vec2 b = theta(std::size_t(q)) - theta(i);
        AtA += a2 * a2.transpose();
        AtB += a2 * b.transpose();
        ++used;
      }
      if (used >= 3 && AtA.determinant() > 1e-12 * AtA.trace() * AtA.trace()) G = AtA.ldlt().solve(AtB).transpose();
    }
    for (vtkIdType id = offsets[i]; id < offsets[i + 1]; ++id) {
      double p[3];
      splats->GetPoint(id, p);
      Vec3 dv = Vec3(p[0], p[1], p[2]) - d.positions[i];
      out[std::size_t(id)] = theta(i) + G * Vec2(dv.dot(t1), dv.dot(t2));
    }
  }
  return out;
}

vtkSmartPointer<vtkActor> checker_actor(vtkPolyData* splats, const std::vector<Vec2>& theta, double size, bool shaded) {
  auto tc = vtkSmartPointer<vtkFloatArray>::New();
  tc->SetName("TCoords");
  tc->SetNumberOfComponents(2);
  tc->SetNumberOfTuples(splats->GetNumberOfPoints());
  for (vtkIdType i = 0; i < splats->GetNumberOfPoints(); ++i)
    tc->SetTuple2(i, theta[std::size_t(i)].x() / (2 * size), theta[std::size_t(i)].y() / (2 * size));  // a texel per square
  splats->GetPointData()->SetTCoords(tc);
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(2, 2, 1);
  img->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) {
      Rgb c = checker_color(x + y);
      for (int k = 0; k < 3; ++k)
        static_cast<unsigned char*>(img->GetScalarPointer(x, y, 0))[k] = (unsigned char)std::lround(255 * c[std::size_t(k)]);
    }
  auto tex = vtkSmartPointer<vtkTexture>::New();
  tex->SetInputData(img);
  tex->InterpolateOff();
  tex->RepeatOn();
  tex->EdgeClampOff();
  auto actor = actor_of(splats, shaded);
  actor->GetMapper()->ScalarVisibilityOff();
  actor->GetProperty()->SetColor(1, 1, 1);
  actor->SetTexture(tex);
  return actor;
}

// Pulls each splat's corners into the patch rectangle holding its point, so patches end in straight edges
// instead of a fringe of half splats (a point outside every rectangle is left alone).
void clamp_to_patches(vtkPolyData* splats, const Points& points, const std::vector<Eigen::AlignedBox2d>& rects) {
  vtkPoints* pts = splats->GetPoints();
  const std::vector<vtkIdType> offsets = splat_offsets(splats);
  for (std::size_t i = 0; i < points.size(); ++i) {
    Vec2 c = points[i].head<2>();
    const Eigen::AlignedBox2d* box = nullptr;
    for (const auto& r : rects)
      if (r.contains(c)) {
        box = &r;
        break;
      }
    if (!box) continue;
    for (vtkIdType id = offsets[i]; id < offsets[i + 1]; ++id) {
      double p[3];
      pts->GetPoint(id, p);
      p[0] = std::clamp(p[0], box->min().x(), box->max().x());
      p[1] = std::clamp(p[1], box->min().y(), box->max().y());
      pts->SetPoint(id, p);
    }
  }
  pts->Modified();
}

vtkSmartPointer<vtkActor> isoline_actor(vtkPolyData* splats, const std::vector<Vec2>& theta, int component, double lo,
                                        double hi, int lines, bool shaded) {
  double span = hi > lo ? hi - lo : 1.0;
  auto tc = vtkSmartPointer<vtkFloatArray>::New();
  tc->SetName("TCoords");
  tc->SetNumberOfComponents(2);
  tc->SetNumberOfTuples(splats->GetNumberOfPoints());
  for (vtkIdType i = 0; i < splats->GetNumberOfPoints(); ++i)
    tc->SetTuple2(i, std::clamp((theta[std::size_t(i)][component] - lo) / span, 0.0, 1.0), 0.5);
  splats->GetPointData()->SetTCoords(tc);
  const int n = 2048;
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(n, 1, 1);
  img->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* px = static_cast<unsigned char*>(img->GetScalarPointer());
  for (int i = 0; i < n; ++i) {
    double t = (i + 0.5) / n, q = t * std::max(1, lines);
    bool on_line = std::abs(q - std::round(q)) * n / std::max(1, lines) < 2.0;  // 2 texels either side
    Rgb c = on_line ? Rgb{0.08, 0.08, 0.10} : scalar_color(t);
    for (int k = 0; k < 3; ++k) px[3 * i + k] = (unsigned char)std::lround(255 * c[std::size_t(k)]);
  }
  auto tex = vtkSmartPointer<vtkTexture>::New();
  tex->SetInputData(img);
  tex->InterpolateOff();
  tex->EdgeClampOn();
  auto actor = actor_of(splats, shaded);
  actor->GetMapper()->ScalarVisibilityOff();
  actor->GetProperty()->SetColor(1, 1, 1);
  actor->SetTexture(tex);
  return actor;
}

// Polylines (3-D, or the (θ1, θ2) plane lifted to height z when `flat`).
vtkSmartPointer<vtkActor> lines_actor(const std::vector<std::vector<Vec3>>& lines, const Rgb& color, double width,
                                      bool flat, double z) {
  auto pts = vtkSmartPointer<vtkPoints>::New();
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  for (const auto& line : lines) {
    if (line.size() < 2) continue;
    cells->InsertNextCell(vtkIdType(line.size()));
    for (const auto& p : line) cells->InsertCellPoint(pts->InsertNextPoint(p.x(), p.y(), flat ? z : p.z()));
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(pts);
  poly->SetLines(cells);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(color[0], color[1], color[2]);
  actor->GetProperty()->SetLineWidth(float(width));
  actor->GetProperty()->LightingOff();
  return actor;
}

std::vector<std::vector<Vec3>> box_outlines(const std::vector<Eigen::AlignedBox2d>& boxes) {
  std::vector<std::vector<Vec3>> out;
  for (const auto& b : boxes) {
    Vec3 a(b.min().x(), b.min().y(), 0), c(b.max().x(), b.max().y(), 0);
    out.push_back({a, Vec3(c.x(), a.y(), 0), c, Vec3(a.x(), c.y(), 0), a});
  }
  return out;
}

std::vector<std::vector<Vec3>> polylines(const std::vector<io::Polyline>& lines) {
  std::vector<std::vector<Vec3>> out;
  for (const auto& l : lines) out.push_back(l.points);
  return out;
}

// Glyphs (spheres or arrows) at points, oriented along vectors when given.
vtkSmartPointer<vtkActor> glyph_actor(const Points& at, const Points* vectors, double scale, const Rgb& color,
                                      bool arrows) {
  auto pts = vtkSmartPointer<vtkPoints>::New();
  auto vec = vtkSmartPointer<vtkDoubleArray>::New();
  vec->SetNumberOfComponents(3);
  vec->SetName("v");
  double vmax = 0;
  if (vectors)
    for (const auto& v : *vectors) vmax = std::max(vmax, v.norm());
  for (std::size_t i = 0; i < at.size(); ++i) {
    if (arrows) {
      // The arrow ends at the point it acts on (the paper's figures): start = point - vector.
      Vec3 v = vmax > 0 ? Vec3((*vectors)[i] / vmax * scale) : Vec3(0, 0, -scale);
      Vec3 s = at[i] - v;
      pts->InsertNextPoint(s.data());
      vec->InsertNextTuple3(v.x(), v.y(), v.z());
    } else {
      pts->InsertNextPoint(at[i].data());
      vec->InsertNextTuple3(0, 0, 1);
    }
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(pts);
  poly->GetPointData()->SetVectors(vec);
  auto glyph = vtkSmartPointer<vtkGlyph3D>::New();
  glyph->SetInputData(poly);
  if (arrows) {
    auto arrow = vtkSmartPointer<vtkArrowSource>::New();
    arrow->SetTipResolution(16);
    arrow->SetShaftResolution(12);
    glyph->SetSourceConnection(arrow->GetOutputPort());
    glyph->SetVectorModeToUseVector();
    glyph->SetScaleModeToScaleByVector();
    glyph->SetScaleFactor(1.0);
  } else {
    auto sphere = vtkSmartPointer<vtkSphereSource>::New();
    sphere->SetThetaResolution(16);
    sphere->SetPhiResolution(12);
    sphere->SetRadius(scale);
    glyph->SetSourceConnection(sphere->GetOutputPort());
    glyph->SetScaleModeToDataScalingOff();
    glyph->OrientOff();
  }
  glyph->Update();
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(glyph->GetOutputPort());
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(color[0], color[1], color[2]);
  actor->GetProperty()->SetSpecular(0.3);
  return actor;
}

// About 5 round values (1, 2 or 5 × 10^k apart) inside [lo, hi]; exact zero where the range crosses it.
std::vector<double> nice_ticks(double lo, double hi) {
  double span = hi - lo;
  if (!(span > 0)) return {lo};
  double raw = span / 4, mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag * (raw / mag < 1.5 ? 1 : raw / mag < 3.5 ? 2 : raw / mag < 7.5 ? 5 : 10);
  std::vector<double> t;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * span; v += step)
    t.push_back(std::abs(v) < 1e-9 * step ? 0.0 : v);
  return t;
}

std::vector<double> category_ticks(const ColorField& f) {
  std::vector<double> t;
  int every = std::max(1, f.categories / 10);
  for (int i = 0; i < f.categories; i += every) t.push_back(f.min + i);
  return t;
}

// The scalar bar's title is centred over the bar, which sits at the right edge: break it into at most
// two lines at spaces or underscores, then shrink the font until the longest line fits the width
// available (`avail` pixels; a bold Arial character is about 0.62 em wide). Returns the text and font.
std::pair<std::string, int> fit_bar_title(const std::string& label, double avail, int font) {
  auto fits = [&](std::size_t chars, int f) { return double(chars) * 0.62 * f <= avail; };
  std::string text = label;
  std::size_t longest = label.size();
  if (!fits(label.size(), font)) {
    // The break (after a space or underscore) that makes the longer line shortest.
    std::size_t best = std::string::npos;
    for (std::size_t i = 0; i + 1 < label.size(); ++i) {
      if (label[i] != ' ' && label[i] != '_') continue;
      std::size_t first = label[i] == ' ' ? i : i + 1, second = label.size() - i - 1;
      if (best == std::string::npos || std::max(first, second) < longest) best = i, longest = std::max(first, second);
    }
    if (best != std::string::npos)
      text = label[best] == ' ' ? label.substr(0, best) + "\n" + label.substr(best + 1)
                                : label.substr(0, best + 1) + "\n" + label.substr(best + 1);
  }
  while (font > 8 && !fits(longest, font)) --font;
  return {text, font};
}

vtkSmartPointer<vtkScalarBarActor> scalar_bar(const ColorField& f, int width, int height) {
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  if (f.kind == FieldKind::categorical) {
    lut->SetNumberOfTableValues(std::max(1, f.categories));
    for (int i = 0; i < f.categories; ++i) {
      Rgb c = category_color(i);
      lut->SetTableValue(i, c[0], c[1], c[2], 1.0);
    }
    lut->SetTableRange(f.min - 0.5, f.max + 0.5);
  } else {
    const int n = 256;
    lut->SetNumberOfTableValues(n);
    for (int i = 0; i < n; ++i) {
      Rgb c = scalar_color(double(i) / (n - 1));
      lut->SetTableValue(i, c[0], c[1], c[2], 1.0);
    }
    double lo = f.min, hi = f.max;
    if (!(hi > lo)) hi = lo + (lo == 0 ? 1 : std::abs(lo) * 1e-6);
    lut->SetTableRange(lo, hi);
  }
  auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
  bar->SetLookupTable(lut);
  int font = std::max(11, height / 34);
  double bw = std::clamp(140.0 / width, 0.08, 0.2);
  auto [title, title_font] = fit_bar_title(f.label, (bw + 0.03) * width - 4, font);
  bar->SetTitle(title.c_str());
  auto labels = vtkSmartPointer<vtkDoubleArray>::New();
  double range[2];
  lut->GetTableRange(range);
  for (double v : f.kind == FieldKind::categorical ? category_ticks(f) : nice_ticks(range[0], range[1]))
    labels->InsertNextValue(v);
  bar->SetCustomLabels(labels);
  bar->UseCustomLabelsOn();
  bar->SetLabelFormat(f.kind == FieldKind::categorical ? "%.0f" : "%-#.3g");
  bar->SetMaximumNumberOfColors(256);
  bar->UnconstrainedFontSizeOn();
  for (auto* tp : {bar->GetTitleTextProperty(), bar->GetLabelTextProperty()}) {
    tp->SetColor(0.1, 0.1, 0.1);
    tp->ShadowOff();
    tp->ItalicOff();
    tp->BoldOff();
    tp->SetFontFamilyToArial();
    tp->SetFontSize(font);
  }
  bar->GetTitleTextProperty()->BoldOn();
  bar->GetTitleTextProperty()->SetFontSize(title_font);
  bar->SetVerticalTitleSeparation(font / 2);
  bar->SetBarRatio(0.3);
  bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  bar->GetPositionCoordinate()->SetValue(1.0 - bw - 0.015, 0.12);
  bar->SetWidth(bw);
  bar->SetHeight(0.72);
  return bar;
}

vtkSmartPointer<vtkTextActor> title_actor(const std::string& text, int width, int height) {
  auto t = vtkSmartPointer<vtkTextActor>::New();
  t->SetInput(text.c_str());
  auto* tp = t->GetTextProperty();
  tp->SetColor(0.1, 0.1, 0.1);
  // The image's height sets the size; a title too long for the width shrinks to fit it (0.62 em a character).
  const int fit = int(0.95 * width / (0.62 * std::max<std::size_t>(text.size(), 1)));
  tp->SetFontSize(std::max(8, std::min(std::max(12, height / 28), fit)));
  tp->SetFontFamilyToArial();
  tp->BoldOn();
  tp->ShadowOff();
  tp->SetJustificationToCentered();
  tp->SetVerticalJustificationToTop();
  t->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  t->GetPositionCoordinate()->SetValue(0.5, 0.975);
  return t;
}

}  // namespace

Vec3 camera_up(const Points& points) {
  if (points.size() < 3) return Vec3::UnitZ();
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : points) mean += p;
  mean /= double(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Vec3& p : points) cov += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);  // ascending eigenvalues
  const Vec3 l = eig.eigenvalues().cwiseMax(0);
  const double low = l[1] / std::max(l[0], 1e-300), high = l[2] / std::max(l[1], 1e-300);
  if (!(std::max(low, high) >= 1.25)) return Vec3::UnitZ();
  const Vec3 axis = eig.eigenvectors().col(low >= high ? 0 : 2);
  int k = 2;
  axis.cwiseAbs().maxCoeff(&k);
  return Vec3::Unit(k);
}

void validate(const Scene& scene, const ImageOptions& o, bool need_file) {
  if (need_file) {
    require(!o.file.empty(), "file is required (a .png path)");
    require(file_extension(o.file) == "png", "file must end in .png: '" + o.file + "'");
  }
  require(o.width >= 16 && o.height >= 16 && o.width <= kMaxImageSide && o.height <= kMaxImageSide,
          "width and height must be in [16, " + std::to_string(kMaxImageSide) + "] (got " + std::to_string(o.width) +
              "x" + std::to_string(o.height) + ")");
  const auto& d = scene.points;
  require(!d.positions.empty(), "nothing to render: the object has no points");
  require(d.normals.empty() || d.normals.size() == d.positions.size(), "normals and positions differ in number");
  for (const auto& p : d.positions) require(finite(p), "a point position is not finite (NaN or infinity)");
  for (const auto& a : d.arrays)
    require(a.components >= 1 && a.values.size() == d.positions.size() * std::size_t(a.components),
            "array '" + a.name + "' does not have one value per point");
  require(scene.markers.force_points.size() == scene.markers.forces.size(),
          "force markers: points and vectors differ in number");
  require(std::isfinite(scene.splat_radius) && scene.splat_radius >= 0, "splat radius must be >= 0");
  if (o.camera.automatic && o.camera.up_given)
    require(finite(o.camera.up) && o.camera.up.norm() > 0, "camera up must be a finite non-zero vector");
  if (!o.camera.automatic) {
    const auto& c = o.camera;
    require(finite(c.position) && finite(c.focal) && finite(c.up), "camera vectors must be finite");
    require((c.position - c.focal).norm() > 0, "camera position and focal point coincide");
    require(c.up.cross(c.position - c.focal).norm() > 1e-12 * c.up.norm() * (c.position - c.focal).norm(),
            "camera up vector is parallel to the view direction");
  }
  for (int k = 0; k < 3; ++k)
    require(o.background[k] >= 0 && o.background[k] <= 1, "background components must be in [0, 1]");
}

Image render_image(const Scene& scene, const ImageOptions& o, RenderInfo* info) {
  log::ScopedTimer timer("render", log::Level::verbose);
  double t0 = log::now();
  validate(scene, o, false);
  const bool domain = scene.view == View::domain;
  const auto& data = scene.points;
  ColorField field = resolve_field(scene, o.color, o);

  Eigen::AlignedBox3d box = bounds_of(scene);
  double diag = std::max(box.sizes().norm(), 1e-12);
  // Domain views are flat: the points, then lines, then nodes and markers stacked just above them.
  const double lift = 1e-3 * diag;

  double t_field = log::now();
  std::vector<double> radii;
  if (scene.splat_radius > 0) {
    radii.assign(data.positions.size(), scene.splat_radius);
  } else {
    radii = kth_neighbour_distance(data.positions, 4);
    for (auto& r : radii) r = kSplatFactor * (r > 0 ? r : 1e-3 * diag);
  }
  double mean_radius = 0;
  for (double r : radii) mean_radius += r;
  mean_radius /= double(radii.size());

  double t_radii = log::now();
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetBackground(o.background[0], o.background[1], o.background[2]);
  // FXAA: one screen-space pass; on llvmpipe 4× multisampling tripled the draw time of 200,000 splats.
  renderer->SetUseFXAA(o.antialias);
  bool bar = o.colorbar && (field.kind == FieldKind::scalar || field.kind == FieldKind::isolines ||
                            field.kind == FieldKind::categorical);
  if (bar) renderer->AddActor2D(scalar_bar(field, o.width, o.height));
  std::string title = o.title.empty() ? scene.title : o.title;
  if (!title.empty()) renderer->AddActor2D(title_actor(title, o.width, o.height));

  // === Camera
  vtkCamera* cam = renderer->GetActiveCamera();
  double px_per_unit = 1;  // image pixels per scene unit at the focal plane
  Vec3 center = box.center();
  double aspect = double(o.width) / o.height;
  // Leave room for the scalar bar on the right and the title on top.
  double free_w = bar ? 0.80 : 0.95, free_h = title.empty() ? 0.95 : 0.86;
  if (!o.camera.automatic) {
    cam->SetPosition(o.camera.position.data());
    cam->SetFocalPoint(o.camera.focal.data());
    cam->SetViewUp(o.camera.up.data());
    renderer->ResetCameraClippingRange();
    px_per_unit = o.height / (2 * (o.camera.position - o.camera.focal).norm() * std::tan(15.0 * M_PI / 180.0));
  } else if (domain) {
    // Parallel projection straight down: equal scales on both axes, so squares in θ stay squares.
    cam->ParallelProjectionOn();
    cam->SetFocalPoint(center.x(), center.y(), 0);
    cam->SetPosition(center.x(), center.y(), diag * 2 + 1);
    cam->SetViewUp(0, 1, 0);
    Vec3 s = box.sizes() + Vec3::Constant(2 * mean_radius);  // splats reach a radius beyond the points
    double half_h = std::max(0.5 * s.y() / free_h, 0.5 * s.x() / (free_w * aspect)) * 1.05;
    cam->SetParallelScale(std::max(half_h, 1e-9));
    px_per_unit = o.height / (2 * std::max(half_h, 1e-9));
    // Shift the view so the data sits in the free region (left of the bar, below the title).
    double dx = 0.5 * (1 - free_w) * 2 * half_h * aspect, dy = 0.5 * (1 - free_h) * 2 * half_h;
    cam->SetFocalPoint(center.x() + dx, center.y() + dy, 0);
    cam->SetPosition(center.x() + dx, center.y() + dy, diag * 2 + 1);
    renderer->ResetCameraClippingRange();
  } else {
    // Oblique view from the front-right, slightly above the up axis: shows depth and the top. In the frame
    // (e1, e2, up) with e1 × e2 = up (x, y, z for z up) the camera lies along 0.55 e1 − e2 + 0.55 up.
    const Vec3 up = o.camera.up_given ? Vec3(o.camera.up.normalized()) : camera_up(data.positions);
    Vec3 e1 = Vec3::Zero();
    {
      int k = 0;
      up.cwiseAbs().maxCoeff(&k);
      e1[(k + 1) % 3] = up[k] < 0 ? -1 : 1;  // the next axis in cyclic order: (x, y, z) for z up, (z, x, y) for y up
      e1 = (e1 - e1.dot(up) * up).normalized();
    }
    const Vec3 e2 = up.cross(e1);
    Vec3 dir = (0.55 * e1 - 1.0 * e2 + 0.55 * up).normalized();
    double view_angle = 30.0;
    cam->SetViewAngle(view_angle);
    double half = std::tan(0.5 * view_angle * M_PI / 180.0);
    // Screen axes (dir points from the focal point to the camera).
    Vec3 right = up.cross(dir).normalized();
    Vec3 true_up = dir.cross(right);
    // Nearest distance at which every point (and marker) lies inside the free region, 10 % margin: a point
    // at depth z toward the camera and lateral offset x needs dist >= z + |x| / (tan(half angle) · extent).
    double dist = 1e-9;
    auto fit_point = [&](const Vec3& p) {
      Vec3 d = p - center;
      double z = d.dot(dir);
      dist = std::max(dist, z + 1.1 * std::abs(d.dot(right)) / (half * aspect * free_w));
      dist = std::max(dist, z + 1.1 * std::abs(d.dot(true_up)) / (half * free_h));
    };
    for (const auto& p : data.positions) fit_point(p);
    for (const auto& p : scene.markers.constraints) fit_point(p);
    // Offset the focal point so the object is centred in the free region (left of the bar, below the title).
    double view_h = 2 * dist * half;  // world height of the view at the focal plane
    px_per_unit = o.height / view_h;
    Vec3 focal = center + right * (0.5 * (1 - free_w) * view_h * aspect) + true_up * (0.5 * (1 - free_h) * view_h);
    cam->SetFocalPoint(focal.data());
    Vec3 pos = focal + dir * dist;
    cam->SetPosition(pos.data());
    cam->SetViewUp(up.data());
    renderer->ResetCameraClippingRange();
  }


  Points flat_normals;  // domain: discs face +z
  // llvmpipe's time goes into triangles: hexagons (4 triangles) only where a splat is large enough on
  // screen to show its shape; smaller ones are squares (2 triangles) with the same inscribed circle
  // (measured, 200,000 splats at 1920×1080: draw 2.0 s with hexagons, 1.1 s with squares, loaded machine).
  int sides = mean_radius * px_per_unit >= kHexagonPixels ? 6 : 4;
  if (sides == 4)
    for (auto& r : radii) r *= std::cos(M_PI / 6) / std::cos(M_PI / 4);
  // Seams on the surface: the splats of two patches overlap by
  // about a splat radius where they meet, each coloured or textured by its own patch (the checker's phase
  // jumps by the seam's translation), and the depth test mixed them per pixel. Each splat is clipped at the
  // bisector plane of every neighbour pair across a seam, so a fragment shows the side of its nearest
  // sample: one line instead of a band (test_render_seams). Only for fields that differ across seams.
  const bool textured = field.kind == FieldKind::checkerboard || field.kind == FieldKind::isolines;
  const int k_seams = 10;
  std::vector<int> nb;
  SeamSides seams;
  if (!domain && (textured || field.kind == FieldKind::categorical)) {
    const io::Array* patch = data.find("patch");
    const io::Array* theta = textured ? data.find("theta") : nullptr;
    if (patch || theta) {
      nb = nearest_neighbours(data.positions, k_seams);
      seams = seam_sides(data.positions, nb, k_seams, patch, theta);
    }
  }
  // Cracks on the surface: the splats of neighbours on two sides of a crack are clipped, whatever the field,
  // each where the crack was on the undeformed surface (the "reference" array, if any), so the tear shows as a
  // gap once its faces part.
  if (!domain && !scene.cuts.empty()) {
    require(scene.cut_theta.size() == data.positions.size() && scene.cut_patch.size() == data.positions.size(),
            "crack cuts need θ and the patch of every point");
    Points reference = data.positions;
    if (const io::Array* r = data.find("reference"); r && r->components == 3)
      for (std::size_t i = 0; i < reference.size(); ++i) reference[i] = Vec3(r->at(i, 0), r->at(i, 1), r->at(i, 2));
    // Neighbours on the undeformed surface: once the faces part, a point's nearest ones across are farther.
    const std::vector<int> nb_reference = nearest_neighbours(reference, k_seams);
    seams = merge(seams, cut_sides(nb_reference, k_seams, scene.cut_theta, scene.cut_patch, scene.cuts, reference));
  }
  auto splats = make_splats(data.positions, domain ? flat_normals : data.normals, radii, field.colors, Vec3::UnitZ(),
                            sides, &seams);
  if (domain && !scene.patch_rects.empty()) clamp_to_patches(splats, data.positions, scene.patch_rects);
  if (textured) {
    // θ at every splat vertex, and a texture: a 2×2 checker (nearest filtering) or a 1-D colour map with
    // the isolines baked in draws square edges and lines at the image's resolution, not the points'.
    std::vector<Vec2> vt = vertex_theta(splats, scene, nb, k_seams, seams);
    if (field.kind == FieldKind::checkerboard)
      renderer->AddActor(checker_actor(splats, vt, field.checker_size, !domain));
    else
      renderer->AddActor(isoline_actor(splats, vt, field.name == "theta1" ? 0 : 1, field.min, field.max, o.isolines,
                                       !domain));
  } else {
    renderer->AddActor(actor_of(splats, !domain));
  }
  double t_splats = log::now();

  if (domain) {
    renderer->AddActor(lines_actor(box_outlines(scene.patch_rects), {0.1, 0.1, 0.1}, 1.5, true, lift));
    if (o.cells)
      renderer->AddActor(lines_actor(box_outlines(scene.cells), {0.3, 0.3, 0.3}, 1.0, true, 1.2 * lift));
    if (!o.support_nodes.empty()) {
      // Chosen supports (paper Fig. 8c): pink, green, then further colours, drawn thick.
      static const Rgb palette[] = {{0.9, 0.2, 0.6}, {0.1, 0.7, 0.2}, {0.1, 0.4, 0.9}, {0.95, 0.6, 0.05}};
      for (std::size_t k = 0; k < o.support_nodes.size(); ++k) {
        const int i = o.support_nodes[k];
        require(i >= 0 && i < int(scene.supports.size()),
                "render: support of node " + std::to_string(i + 1) + " asked for, the scene has " +
                    std::to_string(scene.supports.size()) + " nodes");
        renderer->AddActor(lines_actor(box_outlines({scene.supports[std::size_t(i)]}), palette[k % 4], 3.0, true,
                                       1.6 * lift));
      }
    } else if (o.supports) {
      renderer->AddActor(lines_actor(box_outlines(scene.supports), {0.45, 0.45, 0.45}, 1.0, true, 1.5 * lift));
    }
  }
  renderer->AddActor(lines_actor(polylines(scene.seams), {0.35, 0.35, 0.35}, 2.0, domain, 2 * lift));
  renderer->AddActor(lines_actor(polylines(scene.cracks), {0.35, 0.0, 0.05}, 4.0, domain, 3 * lift));
  if (!scene.nodes.empty()) {
    Points at = scene.nodes;
    if (domain)
      for (auto& p : at) p.z() = 4 * lift;
    auto r = kth_neighbour_distance(at, 1);
    for (auto& x : r) x = std::clamp(0.12 * x, 0.5 * mean_radius, 2.0 * mean_radius);
    renderer->AddActor(actor_of(make_splats(at, {}, r, std::vector<Rgb>(at.size(), Rgb{0.05, 0.05, 0.05}), Vec3::UnitZ()),
                                false));
  }
  if (!scene.zeros.empty()) {
    Points at = scene.zeros;
    if (domain)
      for (auto& p : at) p.z() = 5 * lift;
    renderer->AddActor(actor_of(make_splats(at, {}, std::vector<double>(at.size(), 0.012 * diag),
                                            std::vector<Rgb>(at.size(), Rgb{0.9, 0.0, 0.0}), Vec3::UnitZ()),
                                false));
  }
  if (!scene.markers.constraints.empty())
    renderer->AddActor(glyph_actor(scene.markers.constraints, nullptr, std::max(0.012 * diag, 1.5 * mean_radius),
                                   kPink, false));
  if (!scene.markers.force_points.empty())
    renderer->AddActor(glyph_actor(scene.markers.force_points, &scene.markers.forces, 0.15 * diag, kBlue, true));

  double t_scene = log::now();
  auto image = GlContext::get().render(o.width, o.height, {renderer.Get()});
  double t_draw = log::now();
  Image out = from_vtk(image);
  log::detail("render: " + std::to_string(data.positions.size()) + " points, field " +
              std::to_string(t_field - t0) + " s, radii " + std::to_string(t_radii - t_field) + " s, splats " +
              std::to_string(t_splats - t_radii) + " s, extras " + std::to_string(t_scene - t_splats) + " s, draw " +
              std::to_string(t_draw - t_scene) + " s, read back " + std::to_string(log::now() - t_draw) + " s");
  if (info) {
    info->field = field.name;
    info->label = bar ? field.label : "";
    info->min = field.min;
    info->max = field.max;
    info->checker_size = field.checker_size;
    info->splat_radius = mean_radius;
    info->points = data.positions.size();
    info->seconds = log::now() - t0;
  }
  return out;
}

RenderInfo render_png(const Scene& scene, const ImageOptions& options) {
  double t0 = log::now();
  validate(scene, options, true);
  RenderInfo info;
  Image image = render_image(scene, options, &info);
  write_png(options.file, image);
  info.seconds = log::now() - t0;  // including the PNG encoding
  return info;
}

}  // namespace ps::render
