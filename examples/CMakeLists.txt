# Three small programs that use apart as a library, without its command line. Built by apart's
# own build (add_subdirectory) and, in a test, as a project of its own against the installed
# package: cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=PREFIX
cmake_minimum_required(VERSION 3.20)
project(apart_examples LANGUAGES CXX)
# No C++ standard set here: apart::apart carries cxx_std_20 (tests/package/external_project.sh).
if(NOT TARGET apart::apart)
  find_package(apart 0.1 REQUIRED)
endif()
foreach(example inspect_assembly plan_two_solvers run_config)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE apart::apart)
endforeach()
