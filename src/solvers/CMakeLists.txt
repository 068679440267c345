target_sources(pdp_core PRIVATE loads/load.cpp loads/displacement_layers.cpp
  loads/edge_traction.cpp force_model.cpp explicit.cpp adr.cpp simulation.cpp)
