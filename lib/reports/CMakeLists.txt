# Reports: exploded views (glTF, the web page, PNG through headless Chromium, 2D SVG); the inspect,
# ndbg, precedence and plan reports (each one structure, rendered as JSON and as text); JSON pieces commands share.
add_library(apart_reports STATIC exploded_view.cpp ndbg_report.cpp inspect_report.cpp precedence_report.cpp plan_document.cpp report_json.cpp)
target_link_libraries(apart_reports PUBLIC apart_pipeline nlohmann_json::nlohmann_json)
# The exploded-view page's script: viewer/viewer.js bundled with three.js from the npm registry
# (versions pinned by viewer/package-lock.json) when npm is there; the page inlines it.
find_program(APART_NPM npm)
if(APART_NPM)
  set(APART_VIEWER_DIR ${CMAKE_BINARY_DIR}/viewer)
  set(viewer_src ${PROJECT_SOURCE_DIR}/viewer)
  add_custom_command(OUTPUT ${APART_VIEWER_DIR}/apart-viewer.js
    COMMAND bash ${viewer_src}/build.sh ${APART_VIEWER_DIR}
    DEPENDS ${viewer_src}/viewer.js ${viewer_src}/package.json ${viewer_src}/package-lock.json ${viewer_src}/build.sh ${viewer_src}/validate-gltf.mjs
    COMMENT "Bundling the exploded-view page (three.js from npm)")
  add_custom_target(apart_viewer ALL DEPENDS ${APART_VIEWER_DIR}/apart-viewer.js)
  set_property(SOURCE exploded_view.cpp APPEND PROPERTY COMPILE_DEFINITIONS APART_VIEWER_DIR="${APART_VIEWER_DIR}")
else()
  message(STATUS "npm not found: apart explode will write the glTF scene without its web page")
endif()
