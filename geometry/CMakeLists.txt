# Specimen outlines, flaws and point generation (CGAL predicates, gmsh meshing), from the
# case types of core.
add_library(pdp_geometry STATIC)
target_link_libraries(pdp_geometry PUBLIC pdp_core PRIVATE CGAL::CGAL gmsh::gmsh fmt::fmt)
target_sources(pdp_geometry PRIVATE specimen.cpp flaws.cpp)
target_sources(pdp_geometry PRIVATE gmsh_session.cpp gmsh_outline.cpp flaw_shapes.cpp
  flaw_index.cpp mesh_points.cpp families.cpp)
