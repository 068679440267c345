#include "pipeline/pareto_chart.hpp"

#include "pipeline/chart_style.hpp"
#include "pipeline/png_capture.hpp"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkPen.h>
#include <vtkPlotPoints.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace pdp::pipeline {

namespace {

template <class T>
using Ptr = vtkSmartPointer<T>;

void style_log_axis(vtkAxis* axis, const char* title, int font) {
  style_axis(axis, title, font);
  axis->SetLogScale(true);
}

// A decade or more around [lo, hi], so every marker sits inside the frame.
void log_range(vtkAxis* axis, double lo, double hi) {
  axis->SetBehavior(vtkAxis::FIXED);
  axis->SetRange(std::pow(10.0, std::floor(std::log10(lo))),
                 std::pow(10.0, std::ceil(std::log10(hi) + 1e-9)));
}

// Tableau 10: markers told apart by colour as well as shape.
constexpr std::array<std::array<unsigned char, 3>, 10> kColours{{{31, 119, 180},
                                                                 {255, 127, 14},
                                                                 {44, 160, 44},
                                                                 {214, 39, 40},
                                                                 {148, 103, 189},
                                                                 {140, 86, 75},
                                                                 {227, 119, 194},
                                                                 {127, 127, 127},
                                                                 {188, 189, 34},
                                                                 {23, 190, 207}}};
constexpr std::array<int, 4> kMarkers{vtkPlotPoints::CIRCLE, vtkPlotPoints::SQUARE,
                                      vtkPlotPoints::DIAMOND, vtkPlotPoints::CROSS};

}  // namespace

void write_pareto_chart(const std::vector<ParetoPoint>& points, const std::string& title,
                        const std::string& error_title, int width,
                        const std::filesystem::path& png) {
  std::vector<ParetoPoint> shown;
  for (const auto& p : points)
    if (p.error > 0 && p.wall_s > 0 && std::isfinite(p.error)) shown.push_back(p);
  if (shown.empty())
    throw std::runtime_error("no setting with an error > 0 to plot in " + png.string());

  const int height = width * 7 / 10;
  const int font = std::max(9, width * 24 / 1000);
  auto view = Ptr<vtkContextView>::New();
  view->SetRenderWindow(offscreen_window(width, height));
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  auto chart = Ptr<vtkChartXY>::New();
  view->GetScene()->AddItem(chart);

  double tlo = shown[0].wall_s, thi = tlo, elo = shown[0].error, ehi = elo;
  for (std::size_t i = 0; i < shown.size(); ++i) {
    const ParetoPoint& p = shown[i];
    tlo = std::min(tlo, p.wall_s), thi = std::max(thi, p.wall_s);
    elo = std::min(elo, p.error), ehi = std::max(ehi, p.error);
    auto table = Ptr<vtkTable>::New();
    for (const auto& [name, v] : {std::pair{"wall_s", p.wall_s}, std::pair{"error", p.error}}) {
      auto column = Ptr<vtkDoubleArray>::New();
      column->SetName(name);
      column->InsertNextValue(v);
      table->AddColumn(column);
    }
    auto marker = Ptr<vtkPlotPoints>::New();
    marker->SetInputData(table, 0, 1);
    marker->SetMarkerStyle(kMarkers[i % kMarkers.size()]);
    marker->SetMarkerSize(std::max(10.0f, width / 60.0f));
    const auto& c = kColours[i % kColours.size()];
    marker->SetColor(c[0], c[1], c[2], 255);
    marker->SetLabel(p.label);
    chart->AddPlot(marker);
  }
  style_log_axis(chart->GetAxis(vtkAxis::BOTTOM), "wall time (s)", font);
  style_log_axis(chart->GetAxis(vtkAxis::LEFT), error_title.c_str(), font);
  log_range(chart->GetAxis(vtkAxis::BOTTOM), tlo, thi);
  log_range(chart->GetAxis(vtkAxis::LEFT), elo, ehi);

  chart->SetShowLegend(true);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  style_legend_and_title(chart, title, font);

  write_window_png(view->GetRenderWindow(), png);
}

}  // namespace pdp::pipeline
