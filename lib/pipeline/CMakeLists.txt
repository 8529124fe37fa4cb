# The pipeline: from an input and typed options to a checked assembly, its blocking table and a
# Problem; the option schema shared by the command line and experiment configs. No CGAL here.
add_library(apart_pipeline STATIC pipeline.cpp joint_stage.cpp base_stage.cpp assembly_problem.cpp option_schema.cpp option_spelling.cpp generators.cpp plan_check.cpp contacts_before_clearance.cpp input_defaults.cpp plan_fallbacks.cpp bench_plans.cpp overlap_units.cpp part_merge.cpp seated_inserts.cpp)
target_link_libraries(apart_pipeline PUBLIC apart_planning apart_datasets)
if(APART_WITH_STEP)
  target_link_libraries(apart_pipeline PRIVATE apart_step)
  target_compile_definitions(apart_pipeline PRIVATE APART_WITH_STEP=1)
endif()
