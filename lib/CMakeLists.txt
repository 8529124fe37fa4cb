# One static library per pipeline stage; a stage links only the stages below it.
add_subdirectory(core)
add_subdirectory(model)
add_subdirectory(geometry)
add_subdirectory(blocking)
add_subdirectory(datasets)
if(APART_WITH_STEP)
  add_subdirectory(step)
endif()
