#include <cstdio>
#include <cstdlib>
#include "core/render/render.h"
#include "core/render/plot.h"
#include "core/pointcloud/shapes.h"
using namespace ps;
int main(int argc, char** argv) {
  int n = argc > 1 ? atoi(argv[1]) : 20000;
  int w = argc > 2 ? atoi(argv[2]) : 800, h = argc > 3 ? atoi(argv[3]) : 600;
  auto c = pointcloud::shapes::sphere(1.0, {n, 1});
  render::Scene s;
  s.points.positions = c.positions();
  s.points.normals = c.normals();
  s.title = "sphere coloured by height";
  s.units["z"] = "m";
  render::ImageOptions o;
  o.file = "/tmp/rtest/sphere.png"; o.width = w; o.height = h; o.color = "z";
  for (int i = 0; i < 2; ++i) {
    auto info = render::render_png(s, o);
    printf("%zu points %dx%d: %.3f s radius %g\n", info.points, w, h, info.seconds, info.splat_radius);
  }
  render::PlotOptions p; p.file = "/tmp/rtest/plot.png"; p.title = "error vs time"; p.x_label = "time [s]"; p.y_label = "error"; p.log_x = p.log_y = true;
  p.series = {{"umbrella", {0.1, 1, 10}, {1e-1, 3e-2, 1e-2}}, {"robust", {0.2, 2, 20}, {1e-2, 1e-3, 1e-4}}};
  render::plot_png(p);
  return 0;
}
