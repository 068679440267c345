// The look shared by pdpipe's VTK charts: black axes, titles and legend text scaled from one
// font size, so the response and Pareto charts read alike.
#pragma once

#include <string>

class vtkAxis;
class vtkChartXY;

namespace pdp::pipeline {

void style_axis(vtkAxis* axis, const char* title, int font);
// Legend label size and colour, and the chart title (1.2 x the font).
void style_legend_and_title(vtkChartXY* chart, const std::string& title, int font);

}  // namespace pdp::pipeline
