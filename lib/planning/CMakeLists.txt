# The planning stage: problems on the blocking table, solvers behind one interface. No geometry.
add_library(apart_planning STATIC why_not.cpp floating_why_not.cpp bench_problem.cpp independent_groups.cpp json_values.cpp plan_file.cpp problem.cpp blocker_rows.cpp free_parts.cpp cheapest_free.cpp problem_options.cpp precedence_problem.cpp plan_report.cpp plan.cpp lower_bounds.cpp tool_change_bound.cpp search_tree.cpp solver.cpp
  exact_solver.cpp bnb_solver.cpp greedy_solver.cpp beam_solver.cpp
  wave_propagation.cpp fastener_insertion.cpp wave_solvers.cpp
  edge_cut_decoder.cpp genetic_solver.cpp interchangeable.cpp)
# robin-map (header-only) is the best-first table's index inside exact_solver.cpp only: nothing a
# program that links apart sees, so the installed package does not ask for it.
target_link_libraries(apart_planning PUBLIC apart_precedence nlohmann_json::nlohmann_json PRIVATE $<BUILD_INTERFACE:tsl::robin_map>)
