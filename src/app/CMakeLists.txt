add_executable(pdpipe main.cpp run_command.cpp bench_command.cpp geometry_command.cpp
  bondlaw_command.cpp study_command.cpp accuracy_command.cpp stability_command.cpp progress.cpp case_body.cpp)
target_link_libraries(pdpipe PRIVATE pdp_core pdp_geometry pdp_pipeline CLI11::CLI11)
set_target_properties(pdpipe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
vtk_module_autoinit(TARGETS pdpipe MODULES ${VTK_LIBRARIES})
