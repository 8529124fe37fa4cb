add_library(apart_model STATIC
  mesh.cpp mesh_io.cpp assembly.cpp assembly_io.cpp finding.cpp check_topology.cpp)
target_link_libraries(apart_model PUBLIC apart_core PRIVATE yaml-cpp)
