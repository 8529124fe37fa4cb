add_executable(apart apart.cpp commands.cpp input.cpp table_input.cpp plan_options.cpp problem_input.cpp plan_command.cpp precedence_command.cpp experiment_config.cpp result_store.cpp generated_input.cpp run_command.cpp store_commands.cpp explode_command.cpp inspect_command.cpp import_step_command.cpp ndbg_command.cpp)
target_link_libraries(apart PRIVATE apart_planning apart_datasets CLI11::CLI11 nlohmann_json::nlohmann_json yaml-cpp)
# The revision the binary was built from (HEAD, "-dirty" with local changes), recorded in every
# experiment record and part of each run's key: refreshed on every build, not only at configure.
add_custom_target(apart_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/git_revision.h
          -P ${CMAKE_CURRENT_SOURCE_DIR}/git_revision.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/git_revision.h)
add_dependencies(apart apart_git_revision)
target_include_directories(apart PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
# The exploded-view page's script: viewer/viewer.js bundled with three.js from the npm registry
# (versions pinned by viewer/package-lock.json) when npm is there; apart explode inlines it.
find_program(APART_NPM npm)
if(APART_NPM)
  set(APART_VIEWER_DIR ${CMAKE_BINARY_DIR}/viewer)
  set(viewer_src ${PROJECT_SOURCE_DIR}/viewer)
  add_custom_command(OUTPUT ${APART_VIEWER_DIR}/apart-viewer.js
    COMMAND bash ${viewer_src}/build.sh ${APART_VIEWER_DIR}
    DEPENDS ${viewer_src}/viewer.js ${viewer_src}/package.json ${viewer_src}/package-lock.json ${viewer_src}/build.sh
    COMMENT "Bundling the exploded-view page (three.js from npm)")
  add_custom_target(apart_viewer ALL DEPENDS ${APART_VIEWER_DIR}/apart-viewer.js)
  set_property(SOURCE explode_command.cpp APPEND PROPERTY COMPILE_DEFINITIONS APART_VIEWER_DIR="${APART_VIEWER_DIR}")
else()
  message(STATUS "npm not found: apart explode will write the glTF scene without its web page")
endif()
if(APART_WITH_STEP)
  target_link_libraries(apart PRIVATE apart_step)
  # input.cpp reads STEP too
  target_compile_definitions(apart PRIVATE APART_WITH_STEP=1)
endif()
