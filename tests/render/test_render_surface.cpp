// With DISPLAY unset, a script renders a sphere cloud coloured by height to a PNG
// of the requested size; the PNG is decoded and checked (size, background, object colours, colour bar)
// and compared with an expected image.
#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/common/stage.h"
#include "core/pointcloud/shapes.h"
#include "core/render/render.h"
#include "lua_test_util.h"
#include "render_test_util.h"

namespace ps::render {
namespace {

using test::count_pixels;
using test::near;

std::string run_lua(const std::string& code) { return test::run_lua(code).error; }

TEST(RenderSurface, ScriptRendersSphereColouredByHeight) {
  test::no_display();
  const std::string file = test::out_dir() + "/sphere_height.png";
  std::remove(file.c_str());
  std::string err = run_lua(
      "local c = ps.shapes.sphere{radius = 1, n = 20000, seed = 1}\n"
      "local info = ps.render(c, {file = '" + file + "', width = 480, height = 360, color = 'z',\n"
      "                          title = 'sphere', units = 'm'})\n"
      "assert(info.field == 'z' and info.points == 20000, 'info')\n"
      "assert(math.abs(info.min + 1) < 0.02 and math.abs(info.max - 1) < 0.02, 'range')\n");
  ASSERT_EQ(err, "");
  Image im = read_png(file);
  ASSERT_EQ(im.width, 480);
  ASSERT_EQ(im.height, 360);

  // Background: white, a good part of the image but not all of it.
  long white = count_pixels(im, 0, 0, 480, 360, [](auto p) { return near(p, {1, 1, 1}, 2); });
  EXPECT_GT(white, 0.30 * 480 * 360);
  EXPECT_LT(white, 0.85 * 480 * 360);

  // The object (left of the colour bar): both ends of the colour map, shaded (so compare hues): the
  // bottom cap bluish, the top cap reddish.
  auto bluish = [](auto p) { return p[2] > p[0] + 40; };
  auto reddish = [](auto p) { return p[0] > p[2] + 40; };
  EXPECT_GT(count_pixels(im, 0, 180, 370, 360, bluish), 2000);
  EXPECT_GT(count_pixels(im, 0, 0, 370, 180, reddish), 2000);
  EXPECT_EQ(count_pixels(im, 0, 0, 370, 120, bluish), 0) << "blue (low z) near the top of the sphere";

  // Colour bar: the map's unshaded colours at both ends and the middle, at the right of the image,
  // high values above low ones.
  // Rows of the bar where a run of at least 8 pixels has the colour (antialiased text never does).
  auto rows_of = [&](const Rgb& c) {
    std::vector<int> rows;
    for (int y = 0; y < 360; ++y)
      if (count_pixels(im, 370, y, 480, y + 1, [&](auto p) { return near(p, c, 6); }) >= 8) rows.push_back(y);
    return rows;
  };
  auto top = rows_of(scalar_color(0.98)), mid = rows_of(scalar_color(0.5)), bottom = rows_of(scalar_color(0.02));
  ASSERT_GE(top.size(), 2u);
  ASSERT_GE(mid.size(), 2u);
  ASSERT_GE(bottom.size(), 2u);
  EXPECT_LT(top.back(), mid.front());
  EXPECT_LT(mid.back(), bottom.front());
  // Dark pixels (labels and title text) in the bar's region and at the top centre.
  auto dark = [](auto p) { return p[0] < 80 && p[1] < 80 && p[2] < 80; };
  EXPECT_GT(count_pixels(im, 370, 0, 480, 360, dark), 40) << "no labels on the colour bar";
  EXPECT_GT(count_pixels(im, 160, 0, 320, 30, dark), 30) << "no title";

  test::expect_matches_reference(im, "sphere_height.png");
}

TEST(RenderSurface, RequestedSizesAreHonouredAndImagesReplacedAtomically) {
  test::no_display();
  auto cloud = pointcloud::shapes::sphere(1.0, {3000, 2});
  Scene s;
  s.points.positions = cloud.positions();
  s.points.normals = cloud.normals();
  ImageOptions o;
  o.file = test::out_dir() + "/sizes.png";
  for (auto [w, h] : {std::pair{320, 200}, std::pair{97, 211}, std::pair{640, 480}}) {
    o.width = w;
    o.height = h;
    render_png(s, o);
    Image im = read_png(o.file);
    EXPECT_EQ(im.width, w);
    EXPECT_EQ(im.height, h);
  }
  // A failing render (bad field) leaves the previous image intact.
  o.color = "no_such_field";
  EXPECT_THROW(render_png(s, o), Error);
  EXPECT_EQ(read_png(o.file).width, 640);
}

TEST(RenderSurface, BadOptionsAreClearErrors) {
  Scene s;
  s.points.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0)};
  ImageOptions o;
  o.file = test::out_dir() + "/bad.png";
  auto message = [&](const ImageOptions& opt) {
    try {
      render_png(s, opt);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  ImageOptions a = o;
  a.width = 0;
  EXPECT_NE(message(a).find("width and height"), std::string::npos);
  a = o;
  a.file = "x.jpg";
  EXPECT_NE(message(a).find(".png"), std::string::npos);
  a = o;
  a.color = "lambda";
  EXPECT_NE(message(a).find("no field 'lambda'"), std::string::npos);
  a = o;
  a.color = "checkerboard";
  EXPECT_NE(message(a).find("parameterization"), std::string::npos);
  a = o;
  a.camera.automatic = false;
  a.camera.position = a.camera.focal = Vec3(1, 1, 1);
  EXPECT_NE(message(a).find("coincide"), std::string::npos);
  Scene empty;
  EXPECT_NE([&] {
    try {
      render_png(empty, o);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  }().find("no points"), std::string::npos);
  s.points.positions[1] = Vec3(NAN, 0, 0);
  EXPECT_NE(message(o).find("not finite"), std::string::npos);
}

TEST(RenderSurface, LuaOptionsRejectUnknownNames) {
  test::no_display();
  EXPECT_NE(run_lua("ps.render(ps.shapes.sphere{n = 100}, {file = 'x.png', colr = 'z'})").find("unknown option 'colr'"),
            std::string::npos);
  EXPECT_NE(run_lua("ps.render({}, {file = 'x.png'})").find("cannot render a table"), std::string::npos);
  EXPECT_NE(run_lua("ps.render(ps.shapes.sphere{n = 100}, {file = 'x.png', view = 'domain'})").find("no parameter domain"),
            std::string::npos);
  EXPECT_NE(run_lua("ps.render(ps.shapes.sphere{n = 100}, {file = 'x.png', view = 'side'})").find("invalid view 'side'"),
            std::string::npos);
  EXPECT_NE(run_lua("ps.render(ps.shapes.sphere{n = 100}, {width = 10})").find("file is required"), std::string::npos);
}

// A colour range given (range) or taken from quantiles (clip): the range drawn is reported, and points
// beyond it take the end colours, so the lowest colour covers more of the image as the range narrows.
TEST(RenderSurface, ColourRangeAndClip) {
  test::no_display();
  Scene s;
  auto sphere = pointcloud::shapes::sphere(1.0, {6000, 2});
  s.points.positions = sphere.positions();
  s.points.normals = sphere.normals();
  ImageOptions o;
  o.width = 320;
  o.height = 240;
  o.color = "z";
  o.colorbar = false;
  RenderInfo full, ranged, clipped;
  Image a = render_image(s, o, &full);
  EXPECT_NEAR(full.min, -1, 0.02);
  EXPECT_NEAR(full.max, 1, 0.02);
  o.range_min = 0.2, o.range_max = 0.6;
  Image b = render_image(s, o, &ranged);
  EXPECT_DOUBLE_EQ(ranged.min, 0.2);
  EXPECT_DOUBLE_EQ(ranged.max, 0.6);
  o.range_min = o.range_max = NAN;
  o.clip = 10;  // z is uniform on a sphere (Archimedes): the 10 % and 90 % quantiles are -0.8 and 0.8
  render_image(s, o, &clipped);
  EXPECT_NEAR(clipped.min, -0.8, 0.03);
  EXPECT_NEAR(clipped.max, 0.8, 0.03);
  // The lowest colour of the map (shaded: compare hues, blue dominant over red) covers more of b than a.
  auto low = [](auto p) { return p[2] > 80 && p[2] > p[0] + 40 && !(p[0] > 240 && p[1] > 240); };
  EXPECT_GT(test::count_pixels(b, 0, 0, 320, 240, low), 1.3 * test::count_pixels(a, 0, 0, 320, 240, low));
  o.clip = 0;
  o.range_min = 1, o.range_max = 0;
  EXPECT_THROW(render_image(s, o), Error);
  EXPECT_NE(run_lua("ps.render(ps.shapes.sphere{n = 100}, {file = 'x.png', range = {1, 0}})").find("min < max"),
            std::string::npos);
  EXPECT_NE(run_lua("ps.render(ps.shapes.sphere{n = 100}, {file = 'x.png', clip = 60})").find("clip must be"),
            std::string::npos);
}

// A Cloud's "boundary" field: the loop number per point (0 inside), computed only when asked for. A plate with a
// hole has two loops; the rendered range is 0..2 and the boundary stage ran once (not for the plain render).
TEST(RenderSurface, CloudBoundaryField) {
  test::no_display();
  const test::LuaRun r = test::run_lua(R"(
    local c = ps.shapes.plate{n = 3000}:cut_hole({0, 0, 0}, 0.2)
    local file = ")" + test::out_dir() + R"(/plate_boundary.png"
    ps.render(c, {file = file, color = "z", width = 320, height = 240})
    before = ps.stage_count("boundaries")
    local info = ps.render(c, {file = file, color = "boundary", width = 320, height = 240})
    after = ps.stage_count("boundaries")
    lo, hi, loops = info.min, info.max, #c:boundaries()
  )", {"before", "after", "lo", "hi", "loops"});
  ASSERT_EQ(r.error, "");
  EXPECT_EQ(r.globals.at("loops"), 2);
  EXPECT_EQ(r.globals.at("lo"), 0);
  EXPECT_EQ(r.globals.at("hi"), 2);
  EXPECT_EQ(r.globals.at("after") - r.globals.at("before"), 1);
}

}  // namespace
}  // namespace ps::render
