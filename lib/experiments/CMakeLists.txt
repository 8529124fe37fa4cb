# Experiments: configs (datasets x solvers x seeds), the durable result store, the runner, and
# tables and plots from stores. Everything `apart run`, `merge`, `table` and `plot` do, as a library.
add_library(apart_experiments STATIC experiment_config.cpp result_store.cpp runner.cpp store_tables.cpp build_info.cpp csv_field.cpp ompl_log.cpp store_plots.cpp)
target_link_libraries(apart_experiments PUBLIC apart_pipeline nlohmann_json::nlohmann_json PRIVATE CGAL::CGAL ${CSV_LIBRARY})
target_include_directories(apart_experiments PRIVATE ${CSV_INCLUDE_DIR})
# The revision the library was built from (HEAD, "-dirty" with local changes), recorded in every
# experiment record and part of each run's key: refreshed on every build, not only at configure.
# Only build_info.cpp includes it.
add_custom_target(apart_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/git_revision.h
          -P ${CMAKE_CURRENT_SOURCE_DIR}/git_revision.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/git_revision.h)
add_dependencies(apart_experiments apart_git_revision)
set_property(SOURCE build_info.cpp APPEND PROPERTY INCLUDE_DIRECTORIES ${CMAKE_CURRENT_BINARY_DIR})
if(APART_WITH_STEP)
  target_link_libraries(apart_experiments PRIVATE apart_step)
  set_property(SOURCE build_info.cpp APPEND PROPERTY COMPILE_DEFINITIONS APART_WITH_STEP=1)
endif()
