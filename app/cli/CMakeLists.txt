# exosuit: the headless command-line tool. Links only exo_engine.
file(GLOB EXO_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(exosuit ${EXO_CLI_SOURCES})
target_link_libraries(exosuit PRIVATE exo_engine exo_mesh)
target_compile_definitions(exosuit PRIVATE EXO_VERSION="${PROJECT_VERSION}")
exo_warnings(exosuit)
install(TARGETS exosuit RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
