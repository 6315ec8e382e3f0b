# Package test (label `package`): builds the .deb with cpack in the build tree, extracts it into a
# temporary prefix with dpkg-deb -x (no root), and runs the installed programs there. Included
# from tests/CMakeLists.txt. Needs the programs built first (`cmake --build build`).
set(_exo_pkg_gui OFF)
if(TARGET exosuit-workbench)
  set(_exo_pkg_gui ON)
endif()
add_test(NAME package_deb
         COMMAND ${CMAKE_COMMAND}
                 -DBUILD_DIR=${CMAKE_BINARY_DIR}
                 -DCPACK=${CMAKE_CPACK_COMMAND}
                 -DEXPECT_GUI=${_exo_pkg_gui}
                 -DSHARED_DATA=${EXO_SHARED_DATA_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/package/package_deb.cmake)
# exosuit-workbench creates its QApplication before it handles --version: give it a platform.
set_tests_properties(package_deb PROPERTIES LABELS package TIMEOUT 1200 RUN_SERIAL TRUE
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
