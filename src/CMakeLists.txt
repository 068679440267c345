add_library(pdp_base INTERFACE)
# Includes read "core/...", "solvers/..." (from src/) and "geometry/...", "pipeline/..." (from the top).
target_include_directories(pdp_base INTERFACE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
target_compile_features(pdp_base INTERFACE cxx_std_20)
target_compile_options(pdp_base INTERFACE ${PDP_WARNINGS})

add_library(pdp_core STATIC)
target_link_libraries(pdp_core PUBLIC pdp_base pdp_geometry OpenMP::OpenMP_CXX fmt::fmt
  PRIVATE PkgConfig::TOMLPP nlohmann_json::nlohmann_json VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
add_subdirectory(core)
add_subdirectory(materials)
add_subdirectory(solvers)
add_subdirectory(io)
add_subdirectory(analysis)
