# The apart command: flag bindings and printing over the library (lib/pipeline, lib/experiments).
add_executable(apart apart.cpp commands.cpp pipeline_flags.cpp terminal_report.cpp plan_command.cpp precedence_command.cpp
  run_command.cpp store_commands.cpp explode_command.cpp inspect_command.cpp import_step_command.cpp ndbg_command.cpp)
target_link_libraries(apart PRIVATE apart_experiments apart_pipeline CLI11::CLI11 nlohmann_json::nlohmann_json)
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
