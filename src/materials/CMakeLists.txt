add_library(pdp_materials STATIC rock.cpp bondlaw_table.cpp)
target_link_libraries(pdp_materials PUBLIC pdp_core)
