# sources of pdp_core in src/materials
target_sources(pdp_core PRIVATE rock.cpp bondlaw_table.cpp fracture_energy.cpp)
