# Unit and golden tests (GoogleTest, discovered by ctest), laid out like lib/: tests/<stage>/<file>_test.cpp.
include(GoogleTest)

add_library(apart_test_support STATIC support/test_support.cpp)
target_include_directories(apart_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(apart_test_support PUBLIC apart_experiments apart_reports apart_pipeline apart_planning apart_precedence apart_datasets GTest::gtest)
target_compile_definitions(apart_test_support PUBLIC APART_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

set(APART_TEST_SOURCES
  core/rational_test.cpp
  core/progress_estimate_test.cpp
  core/integer_vector_test.cpp
  core/files_test.cpp
  core/escape_test.cpp
  model/mesh_test.cpp
  model/integer_coordinates_test.cpp
  model/mesh_io_test.cpp
  model/assembly_io_test.cpp
  model/check_topology_test.cpp
  model/polygon_triangulation_test.cpp
  geometry/check_assembly_test.cpp
  geometry/box_pairs_test.cpp
  geometry/cone_union_test.cpp
  geometry/overlap_test.cpp
  geometry/proximity_test.cpp
  geometry/joints_test.cpp
  geometry/coaxial_fits_test.cpp
  geometry/clearance_test.cpp
  geometry/repair_test.cpp
  geometry/blocking_cone_test.cpp
  geometry/merge_convex_pieces_test.cpp
  geometry/mesh_blocking_test.cpp
  geometry/face_box_tree_test.cpp
  geometry/visibility_test.cpp
  blocking/annotations_test.cpp
  blocking/blocking_table_test.cpp
  blocking/table_merge_test.cpp
  blocking/direction_cells_test.cpp
  blocking/direction_index_test.cpp
  blocking/direction_cap_test.cpp
  blocking/boundary_cells_test.cpp
  blocking/closed_union_test.cpp
  blocking/cone_table_test.cpp
  blocking/certify_test.cpp
  blocking/continuous_agrees_test.cpp
  blocking/engines_agree_test.cpp
  blocking/mesh_table_test.cpp
  blocking/two_step_moves_test.cpp
  datasets/families_test.cpp
  datasets/stick_maze_test.cpp
  planning/mask_test.cpp
  planning/interchangeable_test.cpp
  planning/connected_states_test.cpp
  planning/large_problems_test.cpp
  planning/free_parts_test.cpp
  planning/independent_groups_test.cpp
  planning/blocker_rows_test.cpp
  planning/cell_classes_test.cpp
  planning/solvers_test.cpp
  planning/lower_bounds_test.cpp
  planning/why_not_test.cpp
  planning/wave_propagation_test.cpp
  planning/genetic_solver_test.cpp
  planning/giri_examples_test.cpp
  precedence/graphs_test.cpp
  precedence/and_or_test.cpp
  pipeline/pipeline_test.cpp
  pipeline/input_defaults_test.cpp
  pipeline/overlap_units_test.cpp
  pipeline/seated_inserts_test.cpp
  pipeline/option_spelling_test.cpp
  reports/plan_document_test.cpp
  experiments/runner_test.cpp)
add_executable(apart_tests ${APART_TEST_SOURCES})
target_link_libraries(apart_tests PRIVATE apart_test_support GTest::gtest_main ${CSV_LIBRARY})
target_include_directories(apart_tests PRIVATE ${CSV_INCLUDE_DIR})  # the CSV test reads back with libcsv
gtest_discover_tests(apart_tests DISCOVERY_TIMEOUT 60)
# The executables' pthread_once (runtime/quiet_once.cpp), in a test program of its own.
if(APART_QUIET_ONCE AND NOT CMAKE_BUILD_TYPE STREQUAL "Sanitize")
  add_executable(quiet_once_tests runtime/quiet_once_test.cpp ${PROJECT_SOURCE_DIR}/runtime/quiet_once.cpp)
  target_link_libraries(quiet_once_tests PRIVATE GTest::gtest_main)
  gtest_discover_tests(quiet_once_tests DISCOVERY_TIMEOUT 60)
endif()

if(APART_WITH_STEP)
  add_executable(apart_step_tests step/step_import_test.cpp step/opencascade_child_test.cpp step/brep_healing_test.cpp step/slanted_key_test.cpp step/continuous_real_test.cpp step/contacts_before_clearance_test.cpp
                 step/written_step.cpp)
  target_link_libraries(apart_step_tests PRIVATE apart_test_support apart_step apart_blocking apart_pipeline GTest::gtest_main
                        TKXDESTEP TKXCAF TKSTEP TKXSBase TKLCAF TKCAF TKMesh TKShHealing TKBO TKPrim TKTopAlgo TKBRep TKGeomBase TKG3d TKMath TKernel)
  target_include_directories(apart_step_tests SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  gtest_discover_tests(apart_step_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()

# The command line: exit codes and messages a user sees.
add_subdirectory(tools)

# The parsers' fuzz targets: fuzzers in the sanitizer build, regression replays here.
add_subdirectory(fuzz)

# The installed CMake package, used by an external project (examples/ built on its own).
add_test(NAME package.external_project COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/external_project.sh
         ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/package)
set_tests_properties(package.external_project PROPERTIES TIMEOUT 900)

# The Python module: pytest through ctest, and the example script on the starter motor.
if(TARGET apart_python)
  add_test(NAME python.pytest COMMAND ${APART_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  add_test(NAME python.example_starter_motor COMMAND bash -c "set -o pipefail; '${APART_PYTHON}' '${PROJECT_SOURCE_DIR}/examples/python/plan_starter_motor.py' 2>/dev/null | tee /dev/stderr | grep -q '^exact: cost 2.536 (proven optimal): Bolt-1, Bolt-2, Screw-1, Screw-2, CoverCap-1'")
  set_tests_properties(python.pytest python.example_starter_motor PROPERTIES ENVIRONMENT "PYTHONPATH=${APART_PYTHON_DIR};APART_BIN=$<TARGET_FILE:apart>" TIMEOUT 600)
  # pip install . into a fresh virtual environment: the module and its stubs, outside the tree.
  add_test(NAME python.pip_install_in_a_venv COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/pip_install.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
  set_tests_properties(python.pip_install_in_a_venv PROPERTIES TIMEOUT 600)
endif()

# A real cluster sweep: a single-node Slurm started by the test (as root), a job array of 3 over
# a small grid, merged and compared with a single-machine run. Skips (77) where Slurm cannot start.
add_test(NAME slurm.job_array_sweep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_sweep.sh $<TARGET_FILE:apart>
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/slurm)
set_tests_properties(slurm.job_array_sweep PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE)
