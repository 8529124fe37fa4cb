add_library(apart_core STATIC rational.cpp vector.cpp integer_vector.cpp error.cpp input_file.cpp output_file.cpp subprocess.cpp escape.cpp)
# Inside the project headers are included as "core/rational.h"; users of the installed package
# may also write <apart/core/rational.h> (the build tree has include/apart -> lib for the same).
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/include)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/lib ${PROJECT_BINARY_DIR}/include/apart SYMBOLIC)
target_include_directories(apart_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/lib> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
                                             $<INSTALL_INTERFACE:include/apart> $<INSTALL_INTERFACE:include>)
target_link_libraries(apart_core PUBLIC PkgConfig::GMPXX)
