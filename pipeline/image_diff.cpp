#include "pipeline/image_diff.hpp"

#include "pipeline/png_capture.hpp"

#include <vtkImageDifference.h>

#include <stdexcept>
#include <string>

namespace pdp::pipeline {

double image_difference(const std::filesystem::path& a, const std::filesystem::path& b) {
  auto ia = read_png(a);
  auto ib = read_png(b);
  int da[3], db[3];
  ia->GetDimensions(da);
  ib->GetDimensions(db);
  const auto size = [](const int* d) { return std::to_string(d[0]) + "x" + std::to_string(d[1]); };
  // vtkImageDifference reports a huge error for mismatched sizes instead of failing (docs/stack.md
  // §3).
  if (da[0] != db[0] || da[1] != db[1])
    throw std::runtime_error("image sizes differ: " + a.string() + " is " + size(da) + ", " +
                             b.string() + " is " + size(db));
  for (const auto& [img, file] : {std::pair{ia.Get(), &a}, std::pair{ib.Get(), &b}})
    if (img->GetNumberOfScalarComponents() != 3)
      throw std::runtime_error("not an RGB image: " + file->string());
  auto diff = vtkSmartPointer<vtkImageDifference>::New();
  diff->SetInputData(ia);
  diff->SetImageData(ib);
  diff->SetThreshold(kChannelTolerance);
  diff->Update();
  return diff->GetThresholdedError();
}

}  // namespace pdp::pipeline
