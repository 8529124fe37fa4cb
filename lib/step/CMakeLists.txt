# STEP import, kept in its own library so that only the tools link OpenCASCADE.
add_library(apart_step STATIC step_import.cpp opencascade_child.cpp brep_healing.cpp)
target_link_libraries(apart_step PUBLIC apart_model)
target_link_libraries(apart_step PRIVATE TKBinXCAF TKBin TKBinL TKCDF TKXDESTEP TKXCAF TKSTEP TKXSBase TKLCAF TKCAF TKMesh TKShHealing TKTopAlgo TKBRep TKGeomBase TKG3d TKMath TKernel)
target_include_directories(apart_step SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
