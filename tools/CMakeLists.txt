add_executable(apart apart.cpp commands.cpp input.cpp table_input.cpp plan_options.cpp problem_input.cpp plan_command.cpp precedence_command.cpp experiment_config.cpp result_store.cpp generated_input.cpp run_command.cpp store_commands.cpp explode_command.cpp inspect_command.cpp import_step_command.cpp ndbg_command.cpp)
target_link_libraries(apart PRIVATE apart_planning apart_datasets CLI11::CLI11 nlohmann_json::nlohmann_json yaml-cpp)
# The revision the build was configured from, recorded in every experiment record.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE APART_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT APART_GIT_REVISION)
  set(APART_GIT_REVISION unknown)
endif()
set_source_files_properties(run_command.cpp PROPERTIES COMPILE_DEFINITIONS APART_GIT_REVISION="${APART_GIT_REVISION}")
if(APART_WITH_STEP)
  target_link_libraries(apart PRIVATE apart_step)
  # input.cpp reads STEP too
  target_compile_definitions(apart PRIVATE APART_WITH_STEP=1)
endif()
