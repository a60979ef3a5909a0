#pragma once
// Line charts (VTK charts: vtkChartXY) written as PNG: error against run time, convergence ladders.
#include <string>
#include <vector>

#include "core/render/image.h"

namespace ps::render {

struct Series {
  std::string name;
  std::vector<double> x, y;
};

// Mirrors the option table of ps.plot.
struct PlotOptions {
  std::string file;       // .png
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false;
  int width = 800, height = 600;
  std::vector<Series> series;
};

// Checks the options: at least one series, equal x/y lengths, finite values, positive ones on log axes.
void validate(const PlotOptions& options, bool need_file);
Image plot_image(const PlotOptions& options);
// Writes options.file atomically.
void plot_png(const PlotOptions& options);

}  // namespace ps::render
