# The apart command: flag bindings and printing over the library (lib/pipeline, lib/experiments,
# lib/reports).
add_executable(apart apart.cpp commands.cpp pipeline_flags.cpp terminal_report.cpp option_spelling_stream.cpp plan_command.cpp precedence_command.cpp
  run_command.cpp store_commands.cpp explode_command.cpp inspect_command.cpp import_step_command.cpp ndbg_command.cpp)
target_link_libraries(apart PRIVATE apart_experiments apart_pipeline apart_reports CLI11::CLI11 nlohmann_json::nlohmann_json)
apart_fast_runtime(apart)

# The docs' option reference, written from the option schema (docs/reference/options.md).
add_executable(option-reference option_reference.cpp)
target_link_libraries(option-reference PRIVATE apart_pipeline)
