target_sources(pdp_core PRIVATE boundary.cpp force_model.cpp explicit.cpp adr.cpp simulation.cpp quasistatic.cpp)
