add_library(pdp_model STATIC build_body.cpp)
target_link_libraries(pdp_model PUBLIC pdp_geometry pdp_core)
