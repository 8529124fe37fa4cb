add_library(apart_core STATIC rational.cpp vector.cpp integer_vector.cpp error.cpp)
target_include_directories(apart_core PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(apart_core PUBLIC PkgConfig::GMPXX)
