#include "pipeline/chart_style.hpp"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkPen.h>
#include <vtkTextProperty.h>

namespace pdp::pipeline {

void style_axis(vtkAxis* axis, const char* title, int font) {
  axis->SetTitle(title);
  axis->GetTitleProperties()->SetFontSize(font);
  axis->GetTitleProperties()->SetColor(0.0, 0.0, 0.0);
  axis->GetTitleProperties()->BoldOff();
  axis->GetLabelProperties()->SetFontSize(font * 85 / 100);
  axis->GetLabelProperties()->SetColor(0.0, 0.0, 0.0);
  axis->GetPen()->SetColor(0, 0, 0);
}

void style_legend_and_title(vtkChartXY* chart, const std::string& title, int font) {
  chart->GetLegend()->GetLabelProperties()->SetFontSize(font);
  chart->GetLegend()->GetLabelProperties()->SetColor(0.0, 0.0, 0.0);
  chart->SetTitle(title);
  chart->GetTitleProperties()->SetFontSize(font * 12 / 10);
  chart->GetTitleProperties()->SetColor(0.0, 0.0, 0.0);
}

}  // namespace pdp::pipeline
