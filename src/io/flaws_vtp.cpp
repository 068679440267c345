#include "io/flaws_vtp.hpp"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include "io/vtk_xml_file.hpp"

namespace pdp {

void write_polylines_vtp(const std::filesystem::path& file,
                         const std::vector<geometry::Polyline>& lines) {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> cells;
  for (const auto& l : lines) {
    std::vector<vtkIdType> ids;
    for (const auto& p : l.points) ids.push_back(pts->InsertNextPoint(p[0], p[1], 0.0));
    if (l.closed && !ids.empty()) ids.push_back(ids.front());
    cells->InsertNextCell(vtkIdType(ids.size()), ids.data());
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(pts);
  poly->SetLines(cells);
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetInputData(poly);
  write_vtk_xml_atomic(file, *w);
}

}  // namespace pdp
