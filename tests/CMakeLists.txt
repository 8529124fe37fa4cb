# Unit and golden tests (GoogleTest, discovered by ctest), laid out like lib/: tests/<stage>/<file>_test.cpp.
include(GoogleTest)

add_library(apart_test_support STATIC support/test_support.cpp)
target_include_directories(apart_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(apart_test_support PUBLIC apart_experiments apart_pipeline apart_planning apart_precedence apart_datasets GTest::gtest)
target_compile_definitions(apart_test_support PUBLIC APART_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

set(APART_TEST_SOURCES
  core/rational_test.cpp
  core/integer_vector_test.cpp
  model/mesh_test.cpp
  model/mesh_io_test.cpp
  model/assembly_io_test.cpp
  model/check_topology_test.cpp
  geometry/check_assembly_test.cpp
  geometry/clearance_test.cpp
  geometry/repair_test.cpp
  geometry/blocking_cone_test.cpp
  geometry/mesh_blocking_test.cpp
  geometry/visibility_test.cpp
  blocking/direction_cells_test.cpp
  blocking/cone_table_test.cpp
  blocking/engines_agree_test.cpp
  blocking/mesh_table_test.cpp
  blocking/two_step_moves_test.cpp
  datasets/families_test.cpp
  planning/solvers_test.cpp
  planning/wave_propagation_test.cpp
  planning/genetic_solver_test.cpp
  planning/giri_examples_test.cpp
  precedence/graphs_test.cpp
  precedence/and_or_test.cpp
  pipeline/pipeline_test.cpp
  experiments/runner_test.cpp)
add_executable(apart_tests ${APART_TEST_SOURCES})
target_link_libraries(apart_tests PRIVATE apart_test_support GTest::gtest_main)
gtest_discover_tests(apart_tests DISCOVERY_TIMEOUT 60)

if(APART_WITH_STEP)
  add_executable(apart_step_tests step/step_import_test.cpp)
  target_link_libraries(apart_step_tests PRIVATE apart_test_support apart_step apart_blocking GTest::gtest_main)
  gtest_discover_tests(apart_step_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()

# The command line: exit codes and messages a user sees.
add_subdirectory(tools)
