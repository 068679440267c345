# The case loader stands alone (core and the bond laws it validates), so the fuzz harness links
# nothing else.
add_library(pdp_case_io STATIC case_schema.cpp case_toml.cpp case_writer.cpp)
target_link_libraries(pdp_case_io PUBLIC pdp_materials pdp_core PRIVATE PkgConfig::TOMLPP fmt::fmt)

add_library(pdp_io STATIC atomic_file.cpp vtu_series.cpp run_table.cpp flaws_vtp.cpp)
target_link_libraries(pdp_io PUBLIC pdp_case_io pdp_solvers pdp_geometry pdp_core
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
