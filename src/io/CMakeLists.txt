target_sources(pdp_core PRIVATE case_schema.cpp case_toml.cpp case_writer.cpp vtu_series.cpp vtk_xml_file.cpp checkpoint_file.cpp run_table.cpp
  flaws_vtp.cpp)

# The run-folder format and checked file writing, shared by the solver side and the pipeline.
find_package(ZLIB REQUIRED)
add_library(pdp_run_format STATIC run_format.cpp atomic_file.cpp)
target_link_libraries(pdp_run_format PUBLIC pdp_base PRIVATE fmt::fmt nlohmann_json::nlohmann_json
  VTK::CommonCore VTK::IOXML ZLIB::ZLIB)
target_compile_definitions(pdp_run_format PRIVATE PDP_VERSION="${PROJECT_VERSION}")
target_link_libraries(pdp_core PUBLIC pdp_run_format)
