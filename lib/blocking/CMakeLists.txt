# The blocking stage: direction cells and the compiled blocking table. No CGAL here.
add_library(apart_blocking STATIC direction_cells.cpp boundary_cells.cpp direction_index.cpp ndbg_regions.cpp blocking_table.cpp cone_table.cpp closed_union.cpp piece_pair_order.cpp mesh_table.cpp table_merge.cpp certify.cpp separation.cpp sphere_picture.cpp two_step_moves.cpp)
find_package(Threads REQUIRED)
target_link_libraries(apart_blocking PUBLIC apart_geometry Boost::boost Threads::Threads)
