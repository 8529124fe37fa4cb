# One static library per pipeline stage; a stage links only the stages below it.
add_subdirectory(core)
add_subdirectory(model)
add_subdirectory(geometry)
add_subdirectory(blocking)
add_subdirectory(datasets)
add_subdirectory(precedence)
add_subdirectory(planning)
if(APART_WITH_STEP)
  add_subdirectory(step)
endif()
add_subdirectory(pipeline)
add_subdirectory(experiments)
add_subdirectory(reports)

# apart::apart (target apart_all here: `apart` is the command), everything: what an external project links (find_package(apart)).
add_library(apart_all INTERFACE)
set_target_properties(apart_all PROPERTIES EXPORT_NAME apart)
target_link_libraries(apart_all INTERFACE apart_reports apart_experiments apart_pipeline apart_planning apart_precedence apart_datasets apart_blocking
                                      apart_geometry apart_model apart_core)
set(APART_LIBRARIES apart_core apart_model apart_geometry apart_blocking apart_datasets apart_precedence apart_planning
    apart_pipeline apart_experiments apart_reports)
if(APART_WITH_STEP)
  target_link_libraries(apart_all INTERFACE apart_step)
  list(APPEND APART_LIBRARIES apart_step)
endif()
# Per-stage targets as apart::core, apart::planning, ... in the build tree and the package alike.
foreach(lib ${APART_LIBRARIES})
  # The public headers are C++20 (defaulted comparisons, concepts): a project that links any
  # stage compiles as C++20 without setting the standard itself (issue 38).
  target_compile_features(${lib} PUBLIC cxx_std_20)
  string(REPLACE "apart_" "" stage ${lib})
  set_target_properties(${lib} PROPERTIES EXPORT_NAME ${stage})
  add_library(apart::${stage} ALIAS ${lib})
endforeach()
target_compile_features(apart_all INTERFACE cxx_std_20)
add_library(apart::apart ALIAS apart_all)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS apart_all ${APART_LIBRARIES} EXPORT apartTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# Public headers only: geometry/internal holds the CGAL types that stay inside the library.
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/apart
        FILES_MATCHING PATTERN "*.h" PATTERN "internal" EXCLUDE)
install(EXPORT apartTargets NAMESPACE apart:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/apart)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/apartConfig.cmake.in ${PROJECT_BINARY_DIR}/apartConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/apart)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/apartConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/apartConfig.cmake ${PROJECT_BINARY_DIR}/apartConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/apart)
