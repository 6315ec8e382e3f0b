# exo_widgets: Qt 6 widgets (3D view with our own VTK bridge, charts, panels). Knows engine
# types, never computes biomechanics itself.
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
file(GLOB_RECURSE EXO_WIDGET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/include/exo/widgets/*.hpp)
add_library(exo_widgets STATIC ${EXO_WIDGET_SOURCES} ${PROJECT_SOURCE_DIR}/resources/resources.qrc)
target_include_directories(exo_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(exo_widgets PUBLIC exo_engine Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets
                      Qt6::Charts Qt6::Svg Qt6::PrintSupport ${VTK_LIBRARIES} assimp::assimp)
exo_warnings(exo_widgets)
vtk_module_autoinit(TARGETS exo_widgets MODULES ${VTK_LIBRARIES})
