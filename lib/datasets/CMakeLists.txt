# Generated dataset families (scalable, for benchmarks, experiments and property tests).
add_library(apart_datasets STATIC families.cpp random_cells.cpp)
target_link_libraries(apart_datasets PUBLIC apart_geometry)
