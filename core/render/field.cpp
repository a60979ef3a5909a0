#include "core/render/field.h"

#include <algorithm>
#include <cmath>

#include "core/common/error.h"

namespace ps::render {

namespace {

constexpr Rgb kChecker[2] = {{0.94, 0.94, 0.92}, {0.80, 0.16, 0.14}};
constexpr Rgb kSolid = {0.75, 0.76, 0.80};
constexpr Rgb kIsoline = {0.08, 0.08, 0.10};

// Control points of the scalar map: a diverging cool-to-warm ramp, chosen so that luminance rises and
// falls smoothly and the extremes read as "low" and "high" on any background.
struct Stop {
  double t;
  Rgb c;
};
constexpr Stop kStops[] = {{0.00, {0.23, 0.30, 0.75}}, {0.25, {0.55, 0.69, 0.99}}, {0.50, {0.87, 0.86, 0.86}},
                           {0.75, {0.96, 0.60, 0.48}}, {1.00, {0.71, 0.02, 0.15}}};

constexpr Rgb kPalette[] = {{0.12, 0.47, 0.71}, {1.00, 0.50, 0.05}, {0.17, 0.63, 0.17}, {0.84, 0.15, 0.16},
                            {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29}, {0.89, 0.47, 0.76}, {0.50, 0.50, 0.50},
                            {0.74, 0.74, 0.13}, {0.09, 0.75, 0.81}};

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// Per-point values of an array: scalars as they are, vectors and tensors as their (Frobenius) norm.
std::vector<double> array_values(const io::Array& a, bool& is_magnitude) {
  std::size_t n = a.values.size() / std::size_t(a.components);
  std::vector<double> v(n);
  is_magnitude = a.components > 1;
  for (std::size_t i = 0; i < n; ++i) {
    if (a.components == 1) {
      v[i] = a.values[i];
    } else {
      double s = 0;
      for (int c = 0; c < a.components; ++c) s += a.at(i, c) * a.at(i, c);
      v[i] = std::sqrt(s);
    }
  }
  return v;
}

// (θ1, θ2) of every point: the positions in a domain view, else the "theta" array.
std::vector<Vec2> theta_of(const Scene& scene, const std::string& field) {
  const auto& pts = scene.points.positions;
  std::vector<Vec2> t(pts.size());
  if (scene.view == View::domain) {
    for (std::size_t i = 0; i < pts.size(); ++i) t[i] = pts[i].head<2>();
    return t;
  }
  const io::Array* a = scene.points.find("theta");
  require(a && a->components == 2,
          "field '" + field + "' needs the parameterization (a 2-component array 'theta'); this object has none: "
          "parameterize it first (ps.parameterize) and render the Param");
  for (std::size_t i = 0; i < pts.size(); ++i) t[i] = Vec2(a->at(i, 0), a->at(i, 1));
  return t;
}

void finite_range(const std::vector<double>& v, double& lo, double& hi) {
  lo = HUGE_VAL;
  hi = -HUGE_VAL;
  for (double x : v)
    if (std::isfinite(x)) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  if (!(lo <= hi)) lo = hi = 0;
}

std::string with_units(const Scene& scene, const std::string& field, std::string label) {
  auto it = scene.units.find(field);
  if (it != scene.units.end() && !it->second.empty()) label += " [" + it->second + "]";
  return label;
}

}  // namespace

std::vector<std::string> builtin_fields() {
  return {"x", "y", "z", "checkerboard", "theta1", "theta2", "solid"};
}

Rgb scalar_color(double t) {
  if (!std::isfinite(t)) return {0.3, 0.3, 0.3};
  t = std::clamp(t, 0.0, 1.0);
  const int n = int(sizeof(kStops) / sizeof(kStops[0]));
  for (int i = 1; i < n; ++i) {
    if (t <= kStops[i].t) {
      double s = (t - kStops[i - 1].t) / (kStops[i].t - kStops[i - 1].t);
      Rgb c;
      for (int k = 0; k < 3; ++k) c[k] = (1 - s) * kStops[i - 1].c[k] + s * kStops[i].c[k];
      return c;
    }
  }
  return kStops[n - 1].c;
}

Rgb checker_color(int parity) { return kChecker[parity & 1]; }

Rgb category_color(int label) {
  const int n = int(sizeof(kPalette) / sizeof(kPalette[0]));
  return kPalette[((label % n) + n) % n];
}

// The colour range the options ask for (scene.h ImageOptions: range_min/range_max, clip percent).
static void apply_range(const std::vector<double>& values, const ImageOptions& o, double& lo, double& hi) {
  require(o.clip >= 0 && o.clip < 50, "clip must be a percentage in [0, 50)");
  if (o.clip > 0) {
    std::vector<double> v;
    v.reserve(values.size());
    for (double x : values)
      if (std::isfinite(x)) v.push_back(x);
    if (!v.empty()) {
      auto at = [&](double q) {
        auto k = std::size_t(std::clamp(q, 0.0, 1.0) * double(v.size() - 1) + 0.5);
        std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
        return v[k];
      };
      lo = at(o.clip / 100), hi = at(1 - o.clip / 100);
    }
  }
  if (std::isfinite(o.range_min)) lo = o.range_min;
  if (std::isfinite(o.range_max)) hi = o.range_max;
  require(!(lo > hi), "colour range min " + std::to_string(lo) + " is above max " + std::to_string(hi));
}

ColorField resolve_field(const Scene& scene, const std::string& requested, const ImageOptions& options) {
  const auto& data = scene.points;
  const std::size_t n = data.positions.size();
  std::string name = requested;
  if (name.empty()) name = scene.default_color;
  if (name.empty()) {
    if (scene.view == View::domain)
      name = data.find("patch") ? "patch" : "checkerboard";
    else
      name = data.find("max_principal_stress") ? "max_principal_stress" : "z";
  }
  ColorField f;
  f.name = name;

  if (name == "solid") {
    f.kind = FieldKind::solid;
    f.colors.assign(n, kSolid);
    return f;
  }
  if (name == "checkerboard") {
    auto t = theta_of(scene, name);
    double lo = HUGE_VAL, hi = -HUGE_VAL, lo2 = HUGE_VAL, hi2 = -HUGE_VAL;
    for (const auto& p : t) lo = std::min(lo, p.x()), hi = std::max(hi, p.x()), lo2 = std::min(lo2, p.y()), hi2 = std::max(hi2, p.y());
    double s = options.checker_size > 0 ? options.checker_size : (hi > lo ? (hi - lo) / 16 : 1.0);
    if (options.checker_size <= 0 && hi > lo && hi2 > lo2) {
      // About 16 squares along θ1, choosing the count (12..24) whose squares also fit the θ2 extent best: on a
      // periodic chart (a torus, a torus with holes) the last row would otherwise be a sliver of the other
      // phase along the seam, which reads as a defect of the map.
      double best = HUGE_VAL;
      for (int m = 12; m <= 24; ++m) {
        const double size = (hi - lo) / m, rows = (hi2 - lo2) / size;
        const double sliver = std::abs(rows - std::round(rows));  // the last row's shortfall, in squares
        if (sliver < best - 1e-12) best = sliver, s = size;
      }
    }
    require(std::isfinite(s) && s > 0, "checker_size must be a positive number");
    f.kind = FieldKind::checkerboard;
    f.checker_size = s;
    f.colors.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      long long k = (long long)std::floor(t[i].x() / s) + (long long)std::floor(t[i].y() / s);
      f.colors[i] = kChecker[k & 1];
    }
    return f;
  }

  bool magnitude = false;
  std::string label = name;
  if (name == "x" || name == "y" || name == "z") {
    int c = name[0] - 'x';
    const io::Array* pos = scene.view == View::domain ? data.find("position") : nullptr;
    require(scene.view != View::domain || (pos && pos->components == 3),
            "field '" + name + "' in a domain view needs the 3-D positions (array 'position'); this object has none");
    f.values.resize(n);
    for (std::size_t i = 0; i < n; ++i) f.values[i] = pos ? pos->at(i, c) : data.positions[i][c];
  } else if (name == "theta1" || name == "theta2") {
    auto t = theta_of(scene, name);
    int c = name == "theta1" ? 0 : 1;
    f.values.resize(n);
    for (std::size_t i = 0; i < n; ++i) f.values[i] = t[i][c];
    f.kind = FieldKind::isolines;
    label = name;  // VTK's embedded fonts have no Greek letters
  } else if (const io::Array* a = data.find(name)) {
    f.values = array_values(*a, magnitude);
    if (name == "patch") f.kind = FieldKind::categorical;
  } else {
    std::vector<std::string> names = builtin_fields();
    for (const auto& a : data.array_names()) names.push_back(a);
    throw Error("no field '" + name + "' on this object; available: " + join(names));
  }
  require(f.values.size() == n, "field '" + name + "' has " + std::to_string(f.values.size()) +
                                    " values for " + std::to_string(n) + " points");
  if (magnitude) label += " magnitude";
  f.label = with_units(scene, name, label);
  finite_range(f.values, f.min, f.max);
  if (f.kind == FieldKind::scalar) apply_range(f.values, options, f.min, f.max);
  f.colors.resize(n);

  if (f.kind == FieldKind::categorical) {
    f.min = std::floor(f.min);
    f.max = std::floor(f.max);
    f.categories = int(f.max - f.min) + 1;
    for (std::size_t i = 0; i < n; ++i) f.colors[i] = category_color(int(std::lround(f.values[i] - f.min)));
    return f;
  }
  double span = f.max - f.min;
  for (std::size_t i = 0; i < n; ++i)
    f.colors[i] = scalar_color(span > 0 ? std::clamp((f.values[i] - f.min) / span, 0.0, 1.0) : 0.5);
  if (f.kind == FieldKind::isolines && span > 0) {
    require(options.isolines >= 1 && options.isolines <= 1000, "isolines must be in [1, 1000]");
    // A point lies on an isoline when its value is within 6 % of the line spacing of one of the levels.
    double step = span / options.isolines;
    for (std::size_t i = 0; i < n; ++i) {
      double q = (f.values[i] - f.min) / step;
      if (std::abs(q - std::round(q)) < 0.06) f.colors[i] = kIsoline;
    }
  }
  return f;
}

}  // namespace ps::render
