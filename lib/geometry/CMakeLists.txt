# The geometry stage. Each CGAL family sits in its own translation unit (compile time and memory);
# the public headers are CGAL-free.
add_library(apart_geometry STATIC
  check_assembly.cpp box_pairs.cpp face_box_tree.cpp clearance.cpp repair.cpp planar_2.cpp
  convex_pieces.cpp merge_convex_pieces.cpp blocking_cone.cpp mesh_blocking.cpp
  self_intersections.cpp hole_patch.cpp overlap_3.cpp separating_plane.cpp overlap_nef_3.cpp contacts_3.cpp blocking_cone_3.cpp convex_decomposition_3.cpp
  visibility_3.cpp half_spaces.cpp joints.cpp coaxial_fits.cpp sphere_arrangement.cpp proximity_3.cpp convolution.cpp cone_union.cpp cone_merge.cpp)
target_link_libraries(apart_geometry PUBLIC apart_model PRIVATE CGAL::CGAL)
# UBSan's vptr check flags CGAL's own arrangement iterators (I_Filtered_iterator downcasts an
# In_place_list iterator to the derived face type, Arrangement_2_iterators.h:293): CGAL's code,
# not apart's; the Boolean set operations of cone_union.cpp run on the same arrangements. The
# sanitized build checks everything else in these files.
if(CMAKE_BUILD_TYPE STREQUAL "Sanitize")
  set_source_files_properties(sphere_arrangement.cpp cone_union.cpp PROPERTIES COMPILE_OPTIONS "-fno-sanitize=vptr")
endif()
