# exo_mesh: writes and reads triangle meshes (STL, glTF 2) through assimp. A separate library so
# assimp stays out of exo_engine's link interface (assimp is PRIVATE here too).
add_library(exo_mesh STATIC ${CMAKE_CURRENT_SOURCE_DIR}/src/mesh_io.cpp
                            ${CMAKE_CURRENT_SOURCE_DIR}/include/exo/mesh_io.hpp)
target_include_directories(exo_mesh PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(exo_mesh PUBLIC exo_engine PRIVATE assimp::assimp)
set_target_properties(exo_mesh PROPERTIES POSITION_INDEPENDENT_CODE ON)
exo_warnings(exo_mesh)
