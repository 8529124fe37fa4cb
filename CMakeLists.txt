cmake_minimum_required(VERSION 3.20)
project(apart VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(APART_BUILD_TESTS "Build the test suite" ON)
option(APART_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(APART_WITH_STEP "Build STEP import through OpenCASCADE" ON)
option(APART_BUILD_EXAMPLES "Build the example programs (examples/)" ON)
option(APART_BUILD_PYTHON "Build the Python module (pybind11) when pybind11 and Python are found" ON)
option(APART_FUZZ "Build the parsers' fuzz targets as libFuzzer fuzzers (clang; scripts/sanitize.sh)" OFF)
# Static libraries that the Python module (a shared object) links too. Position-independent code
# would otherwise keep calls within a translation unit from being inlined (symbols may be
# interposed in a shared object); nothing of apart's is, so say so: bnb lost ~6 % without it.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)

# All dependencies are Debian packages; scripts/install-deps.sh installs them.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx gmp)
find_package(CGAL 5.5 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tsl-robin-map REQUIRED)  # Debian robin-map-dev: the exact solver's state table
# libcsv (Debian libcsv-dev) quotes the fields of apart's CSV tables; it ships no CMake config.
find_library(CSV_LIBRARY csv REQUIRED)
find_path(CSV_INCLUDE_DIR csv.h REQUIRED)
if(APART_WITH_STEP)
  find_package(OpenCASCADE REQUIRED CONFIG)
endif()
# mimalloc (Debian libmimalloc-dev) is the allocator of the apart program and the benchmarks:
# exact arithmetic allocates on nearly every GMP operation, and with glibc's malloc the continuous
# cells on real CAD took a quarter longer (docs/dependencies.md). Executables only (a library, the Python module or a
# host program keeps its own allocator), and not under the sanitizers, which bring theirs.
option(APART_MIMALLOC "link the apart program and the benchmarks with mimalloc" ON)
if(APART_MIMALLOC AND NOT CMAKE_BUILD_TYPE STREQUAL "Sanitize")
  find_package(mimalloc 2.0 CONFIG QUIET)
endif()
# With it, runtime/quiet_once.cpp: a pthread_once without glibc's system call on every first
# call, which CGAL's lazy kernel makes once per exact number (docs/dependencies.md); also
# executables only and not sanitized (APART_QUIET_ONCE=OFF leaves it out).
option(APART_QUIET_ONCE "give the apart program and the benchmarks runtime/quiet_once.cpp" ON)
function(apart_fast_runtime target)
  if(mimalloc_FOUND)
    target_link_libraries(${target} PRIVATE mimalloc)  # the shared library: it takes over malloc for the process
  endif()
  if(APART_QUIET_ONCE AND NOT CMAKE_BUILD_TYPE STREQUAL "Sanitize")
    target_sources(${target} PRIVATE ${PROJECT_SOURCE_DIR}/runtime/quiet_once.cpp)
  endif()
endfunction()

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# Build type Sanitize (scripts/sanitize.sh, with clang): AddressSanitizer and UndefinedBehavior-
# Sanitizer, stopping at the first report; with APART_FUZZ, libFuzzer's coverage everywhere.
set(CMAKE_CXX_FLAGS_SANITIZE "-O1 -g1 -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all")
set(CMAKE_EXE_LINKER_FLAGS_SANITIZE "-fsanitize=address,undefined")
set(CMAKE_SHARED_LINKER_FLAGS_SANITIZE "-fsanitize=address,undefined")
if(APART_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

add_subdirectory(lib)
add_subdirectory(tools)
add_subdirectory(experiments)
if(APART_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(APART_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(APART_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
