// Plots: line charts written as PNG, log-log axes, clear errors for bad series.
#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/render/field.h"
#include "core/render/plot.h"
#include "render_test_util.h"

namespace ps::render {
namespace {

TEST(RenderPlot, LogLogLinesAreDrawn) {
  test::no_display();
  PlotOptions o;
  o.file = test::out_dir() + "/plot_loglog.png";
  o.title = "error against time";
  o.x_label = "time [s]";
  o.y_label = "error";
  o.log_x = o.log_y = true;
  o.width = 640;
  o.height = 480;
  o.series = {{"first", {0.1, 1, 10}, {1e-1, 1e-2, 1e-3}}, {"second", {0.2, 2, 20}, {1e-2, 1e-4, 1e-6}}};
  plot_png(o);
  Image im = read_png(o.file);
  ASSERT_EQ(im.width, 640);
  ASSERT_EQ(im.height, 480);
  // Each series' colour (the palette's first two) covers a line across the plot, not just its legend.
  for (int s = 0; s < 2; ++s) {
    Rgb c = category_color(s);
    int x0 = im.width, x1 = 0;
    for (int y = 0; y < im.height; ++y)
      for (int x = 0; x < im.width; ++x)
        if (test::near(im.at(x, y), c, 40)) x0 = std::min(x0, x), x1 = std::max(x1, x);
    EXPECT_GT(x1 - x0, im.width / 3) << "series " << s + 1 << " not drawn";
  }
}

TEST(RenderPlot, BadSeriesAreClearErrors) {
  PlotOptions o;
  o.file = test::out_dir() + "/plot_bad.png";
  EXPECT_THROW(plot_png(o), Error);  // no series
  o.series = {{"a", {1, 2}, {1}}};
  try {
    plot_png(o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("x has 2 values but y has 1"), std::string::npos);
  }
  o.series = {{"a", {1, 2}, {0, 1}}};
  o.log_y = true;
  try {
    plot_png(o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not positive on a logarithmic y axis"), std::string::npos);
  }
}

}  // namespace
}  // namespace ps::render
