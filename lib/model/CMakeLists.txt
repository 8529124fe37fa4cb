add_library(apart_model STATIC
  mesh.cpp integer_coordinates.cpp mesh_io.cpp assembly.cpp assembly_io.cpp strict_yaml.cpp finding.cpp check_topology.cpp
  polygon_triangulation.cpp)
# CGAL only inside polygon_triangulation.cpp (simplicity sweep, constrained triangulation).
target_link_libraries(apart_model PUBLIC apart_core yaml-cpp PRIVATE CGAL::CGAL)
