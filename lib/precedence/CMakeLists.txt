# The precedence stage: graphs read off the blocking table (Boost.Graph), AND/OR precedence and
# the precedence file. No CGAL here.
add_library(apart_precedence STATIC graphs.cpp and_or.cpp dot.cpp)
target_link_libraries(apart_precedence PUBLIC apart_blocking)
