#include "pipeline/run_folder.hpp"

#include <vtkAbstractArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkStringArray.h>
#include <vtkXMLPUnstructuredGridReader.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "io/run_format.hpp"

namespace fs = std::filesystem;
namespace rf = pdp::run_format;

namespace pdp::pipeline {

namespace {

void require_file(const fs::path& file) {
  if (!fs::is_regular_file(file)) throw std::runtime_error("missing file: " + file.string());
}

void add_string(vtkFieldData* fd, const char* name, const std::string& value) {
  vtkNew<vtkStringArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

}  // namespace

std::vector<FrameEntry> read_series(const fs::path& rundir) {
  std::vector<rf::SeriesEntry> entries = rf::read_series(rundir);
  if (entries.empty())
    throw std::runtime_error("no frames listed in " + (rundir / rf::kSeries).string());
  // By step, not by time: the quasi-static solver's time is its signed load level, which
  // decreases in a compression run.
  std::stable_sort(
      entries.begin(), entries.end(),
      [](const rf::SeriesEntry& a, const rf::SeriesEntry& b) { return a.step < b.step; });
  std::vector<FrameEntry> frames;
  for (const auto& e : entries) frames.push_back({e.time, rundir / e.file});
  return frames;
}

vtkSmartPointer<vtkUnstructuredGrid> read_frame(const fs::path& vtu) {
  require_file(vtu);
  // A run over several MPI ranks writes its frames as .pvtu, one piece per rank.
  vtkSmartPointer<vtkUnstructuredGrid> grid;
  if (vtu.extension() == ".pvtu") {
    auto reader = vtkSmartPointer<vtkXMLPUnstructuredGridReader>::New();
    reader->SetFileName(vtu.c_str());
    reader->Update();
    grid = reader->GetOutput();
  } else {
    auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
    reader->SetFileName(vtu.c_str());
    reader->Update();
    grid = reader->GetOutput();
  }
  if (!grid || grid->GetNumberOfPoints() == 0)
    throw std::runtime_error("frame has no points: " + vtu.string());
  // The run's labels live in run.json, beside frames/ (frames carry numbers only, for readers
  // such as meshio that take no strings).
  const fs::path rundir = vtu.parent_path().parent_path();
  if (rf::is_run_folder(rundir)) {
    const rf::RunIdentity id = rf::read_run_json(rundir);
    add_string(grid->GetFieldData(), "case_name", id.case_name);
    add_string(grid->GetFieldData(), "time_unit", id.time_unit);
  }
  return grid;
}

vtkSmartPointer<vtkPolyData> read_flaws(const fs::path& rundir) {
  const fs::path vtp = rundir / rf::kFlaws;
  if (!fs::exists(vtp)) return nullptr;
  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName(vtp.c_str());
  reader->Update();
  return reader->GetOutput();
}

Table read_response(const fs::path& rundir) { return rf::read_table(rundir / rf::kResponse); }

bool has_field(vtkUnstructuredGrid* frame, const char* name) {
  return frame->GetFieldData() && frame->GetFieldData()->GetAbstractArray(name);
}

double field_number(vtkUnstructuredGrid* frame, const char* name) {
  vtkDataArray* a = frame->GetFieldData() ? frame->GetFieldData()->GetArray(name) : nullptr;
  if (!a || a->GetNumberOfTuples() < 1)
    throw std::runtime_error(std::string("frame field data lacks '") + name + "'");
  return a->GetComponent(0, 0);
}

std::string field_string(vtkUnstructuredGrid* frame, const char* name) {
  auto* s = frame->GetFieldData()
                ? vtkStringArray::SafeDownCast(frame->GetFieldData()->GetAbstractArray(name))
                : nullptr;
  return s && s->GetNumberOfValues() > 0 ? s->GetValue(0) : std::string();
}

std::string case_label(vtkUnstructuredGrid* frame, const fs::path& rundir) {
  const std::string name = field_string(frame, "case_name");
  if (!name.empty()) return name;
  fs::path dir = fs::absolute(rundir).lexically_normal();
  if (!dir.has_filename()) dir = dir.parent_path();  // "runs/a/" names the folder "a"
  return dir.filename().string();
}

}  // namespace pdp::pipeline
