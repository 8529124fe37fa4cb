add_executable(apart apart.cpp commands.cpp input.cpp table_input.cpp plan_options.cpp problem_input.cpp plan_command.cpp precedence_command.cpp experiment_config.cpp run_command.cpp inspect_command.cpp import_step_command.cpp ndbg_command.cpp)
target_link_libraries(apart PRIVATE apart_planning CLI11::CLI11 nlohmann_json::nlohmann_json yaml-cpp)
if(APART_WITH_STEP)
  target_link_libraries(apart PRIVATE apart_step)
  # input.cpp reads STEP too
  target_compile_definitions(apart PRIVATE APART_WITH_STEP=1)
endif()
