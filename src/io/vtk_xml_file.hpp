// Writing a VTK XML file atomically with its errors checked (atomic_file.hpp): VTK reports a
// full disk only through the writer's error code, which Write()'s result does not always carry.
#pragma once

#include <filesystem>

class vtkXMLWriter;

namespace pdp {

// Runs `writer` (input and options set) into a temporary file, then renames it to `file`.
void write_vtk_xml_atomic(const std::filesystem::path& file, vtkXMLWriter& writer);

}  // namespace pdp
