cmake_minimum_required(VERSION 3.25)
project(ExosuitWorkbench VERSION 0.1.0
        DESCRIPTION "Design workbench for cable-driven walking-assistance exosuits"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(EXO_BUILD_GUI "Build the Qt 6 / VTK workbench and its widgets" ON)
option(EXO_BUILD_TESTS "Build the GoogleTest / QtTest suites" ON)
option(EXO_BUILD_BENCHMARKS "Build the Google Benchmark programs in tests/bench" ON)
option(EXO_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(EXO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
set(EXO_SHARED_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder with the shared gait data the tests read (read-only)")

include(GNUInstallDirs)
include(cmake/ExoHelpers.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(engine)
# exo_mesh (pulley meshes through assimp, kept out of exo_engine's link interface).
find_package(assimp REQUIRED)
add_subdirectory(engine/mesh)
add_subdirectory(app/cli)

if(EXO_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Charts Svg
                                           PrintSupport Test)
  # Debian's VTK config needs MPI::MPI_C to exist before it is found.
  find_package(MPI COMPONENTS C REQUIRED)
  find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel CommonTransforms
               FiltersSources FiltersCore FiltersGeneral RenderingCore RenderingOpenGL2
               RenderingAnnotation InteractionStyle IOImage)
  find_package(assimp REQUIRED)
  add_subdirectory(widgets)
  add_subdirectory(app/gui)
endif()

if(EXO_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

include(cmake/Packaging.cmake)
