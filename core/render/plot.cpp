#include "core/render/plot.h"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/render/field.h"
#include "core/render/gl_context.h"

namespace ps::render {

void validate(const PlotOptions& o, bool need_file) {
  if (need_file) {
    require(!o.file.empty(), "file is required (a .png path)");
    require(file_extension(o.file) == "png", "file must end in .png: '" + o.file + "'");
  }
  require(o.width >= 16 && o.height >= 16 && o.width <= kMaxImageSide && o.height <= kMaxImageSide,
          "width and height must be in [16, " + std::to_string(kMaxImageSide) + "]");
  require(!o.series.empty(), "series must hold at least one series");
  for (std::size_t s = 0; s < o.series.size(); ++s) {
    const auto& sr = o.series[s];
    std::string what = "series " + std::to_string(s + 1) + (sr.name.empty() ? "" : " ('" + sr.name + "')");
    require(!sr.x.empty(), what + ": x is empty");
    require(sr.x.size() == sr.y.size(), what + ": x has " + std::to_string(sr.x.size()) + " values but y has " +
                                            std::to_string(sr.y.size()));
    for (std::size_t i = 0; i < sr.x.size(); ++i) {
      require(std::isfinite(sr.x[i]) && std::isfinite(sr.y[i]), what + ": value " + std::to_string(i + 1) + " is not finite");
      require(!o.log_x || sr.x[i] > 0, what + ": x[" + std::to_string(i + 1) + "] = " + std::to_string(sr.x[i]) +
                                          " is not positive on a logarithmic x axis");
      require(!o.log_y || sr.y[i] > 0, what + ": y[" + std::to_string(i + 1) + "] = " + std::to_string(sr.y[i]) +
                                          " is not positive on a logarithmic y axis");
    }
  }
}

namespace {

// Decade ticks over the data's range (plus 2× and 5× when it spans few decades), labelled with the
// values themselves.
void log_axis(vtkAxis* axis, bool x, const std::vector<Series>& series) {
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (const auto& s : series)
    for (double v : x ? s.x : s.y) lo = std::min(lo, std::log10(v)), hi = std::max(hi, std::log10(v));
  double a = std::floor(lo + 1e-9), b = std::ceil(hi - 1e-9);
  if (b <= a) b = a + 1;
  auto positions = vtkSmartPointer<vtkDoubleArray>::New();
  auto labels = vtkSmartPointer<vtkStringArray>::New();
  bool minor = b - a <= 3;
  for (int k = int(a); k <= int(b); ++k)
    for (double m : {1.0, 2.0, 5.0}) {
      if (m > 1 && (!minor || k == int(b))) continue;
      double p = k + std::log10(m);
      char buf[32];
      std::snprintf(buf, sizeof buf, "%g", m * std::pow(10.0, k));
      positions->InsertNextValue(p);
      labels->InsertNextValue(buf);
    }
  axis->SetCustomTickPositions(positions, labels);
  axis->SetBehavior(vtkAxis::FIXED);
  axis->SetRange(a, b);
}

}  // namespace

Image plot_image(const PlotOptions& o) {
  validate(o, false);
  auto chart = vtkSmartPointer<vtkChartXY>::New();
  chart->SetTitle(o.title);
  int font = std::max(10, o.height / 40);
  chart->GetTitleProperties()->SetFontSize(font + 4);
  chart->GetTitleProperties()->BoldOn();
  chart->SetShowLegend(o.series.size() > 1 || !o.series[0].name.empty());
  chart->GetLegend()->GetLabelProperties()->SetFontSize(font);
  std::vector<vtkSmartPointer<vtkTable>> tables;  // kept alive until the chart is drawn
  for (std::size_t s = 0; s < o.series.size(); ++s) {
    const auto& sr = o.series[s];
    auto table = vtkSmartPointer<vtkTable>::New();
    auto x = vtkSmartPointer<vtkDoubleArray>::New();
    x->SetName("x");
    auto y = vtkSmartPointer<vtkDoubleArray>::New();
    y->SetName(sr.name.empty() ? ("series " + std::to_string(s + 1)).c_str() : sr.name.c_str());
    table->AddColumn(x);
    table->AddColumn(y);
    table->SetNumberOfRows(vtkIdType(sr.x.size()));
    for (std::size_t i = 0; i < sr.x.size(); ++i) {
      table->SetValue(vtkIdType(i), 0, o.log_x ? std::log10(sr.x[i]) : sr.x[i]);
      table->SetValue(vtkIdType(i), 1, o.log_y ? std::log10(sr.y[i]) : sr.y[i]);
    }
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(table, 0, 1);
    Rgb c = category_color(int(s));
    line->SetColor((unsigned char)(255 * c[0]), (unsigned char)(255 * c[1]), (unsigned char)(255 * c[2]), 255);
    line->SetWidth(2.5);
    tables.push_back(table);
  }
  struct AxisSpec {
    int id;
    const std::string& label;
    bool log;
  };
  for (const AxisSpec& a : {AxisSpec{vtkAxis::BOTTOM, o.x_label, o.log_x}, AxisSpec{vtkAxis::LEFT, o.y_label, o.log_y}}) {
    vtkAxis* axis = chart->GetAxis(a.id);
    axis->SetTitle(a.label);
    // Logarithmic axes plot log10 of the data on a linear axis with ticks labelled 10^k: Debian's VTK 9.1
    // vtkChartXY drew no lines at all with vtkAxis::SetLogScale (axes and legend only).
    if (a.log) log_axis(axis, a.id == vtkAxis::BOTTOM, o.series);
    axis->GetTitleProperties()->SetFontSize(font);
    axis->GetLabelProperties()->SetFontSize(font - 2);
    axis->SetGridVisible(true);
  }
  auto actor = vtkSmartPointer<vtkContextActor>::New();
  actor->GetScene()->AddItem(chart);
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetBackground(1, 1, 1);
  renderer->AddActor(actor);
  return from_vtk(GlContext::get().render(o.width, o.height, {renderer.Get()}));
}

void plot_png(const PlotOptions& o) {
  validate(o, true);
  write_png(o.file, plot_image(o));
}

}  // namespace ps::render
