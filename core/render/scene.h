#pragma once
// What the renderer draws: plain data (core/io PointData and a few lists), never stage objects, so
// ps_render depends only on ps_common and ps_io. Lua providers (scripting/scene_source.h) turn a Cloud,
// a Param or a Shell into a Scene; C++ callers and tests fill one directly.
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/common/types.h"
#include "core/io/point_data.h"

namespace ps::render {

// === What is shown
enum class View {
  surface,  // the 3-D points as oriented, shaded splats
  domain,   // the parameter plane: points at (θ1, θ2, 0), flat colours, parallel projection
};

// The paper's constraint and force markers (Figs. 7-10): pink balls and blue arrows.
struct Markers {
  Points constraints;   // constrained points: pink balls
  Points force_points;  // where forces act ...
  Points forces;        // ... and the force vectors (same size): blue arrows, the largest 15 % of the scene size
};

struct Scene {
  View view = View::surface;
  // surface: 3-D positions with unit normals (no normals: splats face the camera);
  // domain: positions (θ1, θ2, 0).
  // Arrays the fields read (field.h): "theta" (2 components: checkerboard and isolines in a surface view;
  // a domain view uses the positions), "patch", "lambda", "max_principal_stress", "displacement"
  // (3 components: shown as magnitude), "position" (3-D positions, for x/y/z in a domain view), any other.
  io::PointData points;
  // Splat radius in scene units; 0: 0.8 × each point's 4th-neighbour distance (covers blue-noise
  // sampling without holes and adapts to the conformal factor in a domain view).
  double splat_radius = 0;

  // === Extras, in the view's coordinates (domain: the (θ1, θ2) plane, z ignored)
  std::vector<Eigen::AlignedBox2d> patch_rects;  // patch rectangles: thin black outlines (domain)
  Points nodes;                                  // simulation nodes: small black dots (domain)
  std::vector<Eigen::AlignedBox2d> supports;     // node supports, in node order: square outlines (domain)
  std::vector<Eigen::AlignedBox2d> cells;        // quadtree leaf cells (paper Fig. 9a): thin outlines (domain)
  Points zeros;                                  // zero points of the 1-form: red dots
  std::vector<io::Polyline> seams;               // seams between patches: grey lines
  std::vector<io::Polyline> cracks;              // crack polylines: thick dark red lines
  // Surface view: lines the surface is cut along (cracks), in the (θ1, θ2) plane of patch `tag`, with every
  // point's θ and patch (cut_theta, cut_patch: one per point). The splats of two neighbours whose θ segment
  // crosses a cut are clipped at their bisector plane, as at seams, so an opening tear shows as a gap.
  std::vector<io::Polyline> cuts;
  std::vector<Vec2> cut_theta;
  std::vector<int> cut_patch;
  Markers markers;

  // === Labels and defaults (set by the provider; ImageOptions override them)
  std::string title;
  std::string default_color;                     // field when the options name none ("" → view default)
  std::map<std::string, std::string> units;      // field name → units on the scalar bar ("Pa")
};

// A camera given by the script, or automatic framing.
struct Camera {
  bool automatic = true;  // surface: bounding sphere seen obliquely from the front, z up; domain: from +z
  Vec3 position{0, -5, 2}, focal{0, 0, 0}, up{0, 0, 1};
  // Automatic framing: the up axis of the view. up_given: `up` as set; otherwise chosen from the points'
  // principal axes (camera_up, render.h).
  bool up_given = false;
};

// Mirrors the option table of ps.render (docs/API.md "Rendering").
struct ImageOptions {
  std::string file;             // .png, written atomically
  int width = 1024, height = 768;
  std::string color;            // field name (field.h); "" → scene.default_color, else the view's default
  Camera camera;
  bool colorbar = true;         // scalar bar with the field's name and units (none for checkerboard/solid)
  std::string title;            // "" → scene.title
  double checker_size = 0;      // side of a checkerboard square in θ units; 0 → θ1 extent / (12..24), fitting θ2
  int isolines = 16;            // theta1/theta2 fields: number of isolines over the range
  // Colour range of a scalar field: [range_min, range_max] when given (NaN → the data's), else the data's
  // range with `clip` percent of the points allowed beyond each end (a point load's stress spike would
  // otherwise paint the whole surface in the lowest colour). Values outside get the end colours.
  double range_min = std::numeric_limits<double>::quiet_NaN(), range_max = std::numeric_limits<double>::quiet_NaN();
  double clip = 0;
  Vec3 background{1, 1, 1};
  bool antialias = true;        // FXAA (smooths splat and line edges; text is anti-aliased anyway)
  bool supports = false;        // domain: draw the node supports (square outlines) over the points
  // domain: draw only these supports (indices into Scene::supports), each in its own colour, their
  // overlaps visible (paper Fig. 8c); empty: all of them in grey when `supports` is set.
  std::vector<int> support_nodes;
  bool cells = false;           // domain: draw the quadtree leaf cells (Scene::cells)
};

// What render_png drew (tests and logs read it).
struct RenderInfo {
  std::string field;            // resolved field name
  std::string label;            // scalar bar title ("" when none was drawn)
  double min = 0, max = 0;      // colour range
  double checker_size = 0;      // checkerboard square side used (θ units), 0 if not a checkerboard
  double splat_radius = 0;      // mean splat radius
  std::size_t points = 0;
  double seconds = 0;
};

}  // namespace ps::render
