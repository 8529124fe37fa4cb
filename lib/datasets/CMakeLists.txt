# Generated dataset families (scalable, for benchmarks, experiments and property tests).
add_library(apart_datasets STATIC cylinders.cpp families.cpp random_cells.cpp random_precedence.cpp stick_maze.cpp)
target_link_libraries(apart_datasets PUBLIC apart_geometry apart_precedence)
