# exo_engine: C++20 + Eigen only. No Qt and no VTK in its headers or its link interface.
file(GLOB_RECURSE EXO_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB_RECURSE EXO_ENGINE_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/exo/*.hpp)
add_library(exo_engine STATIC ${EXO_ENGINE_SOURCES} ${EXO_ENGINE_HEADERS})
target_include_directories(exo_engine PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(exo_engine PUBLIC Eigen3::Eigen Threads::Threads
                                 PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(exo_engine PRIVATE
  EXO_VERSION="${PROJECT_VERSION}"
  EXO_INSTALL_DATADIR="${CMAKE_INSTALL_FULL_DATADIR}/exosuit-workbench")
set_target_properties(exo_engine PROPERTIES POSITION_INDEPENDENT_CODE ON)
exo_warnings(exo_engine)
