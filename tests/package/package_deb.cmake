# cmake -DBUILD_DIR=... -DCPACK=... -DEXPECT_GUI=ON|OFF -DSHARED_DATA=... -P package_deb.cmake
# 1. cpack -G DEB in BUILD_DIR; 2. dpkg-deb -x into a fresh prefix; 3. the package holds the
# programs, desktop entry, icon, AppStream metadata, catalogue and data; 4. the installed
# programs run from the prefix: exosuit --version, exosuit-workbench --version, exosuit inspect
# on an installed data file, and exosuit export (2 subjects) finding the installed catalogue and
# data through the documented search order (no EXO_DATA_DIR).
cmake_minimum_required(VERSION 3.22)
function(check_run)
  cmake_parse_arguments(R "" "NAME;EXPECT" "COMMAND" ${ARGN})
  execute_process(COMMAND ${R_COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err WORKING_DIRECTORY ${WORK})
  message(STATUS "${R_NAME}: rc=${rc}\n${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${R_NAME} failed (${rc})")
  endif()
  if(R_EXPECT AND NOT "${out}" MATCHES "${R_EXPECT}")
    message(FATAL_ERROR "${R_NAME}: output does not match '${R_EXPECT}'")
  endif()
  set(LAST_OUT "${out}" PARENT_SCOPE)
endfunction()

set(WORK ${BUILD_DIR}/package-test)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
check_run(NAME cpack COMMAND ${CPACK} -G DEB -B ${WORK}/out --config ${BUILD_DIR}/CPackConfig.cmake)
file(GLOB debs ${WORK}/out/*.deb)
list(LENGTH debs n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "expected one .deb, found: ${debs}")
endif()
check_run(NAME dpkg-deb-info COMMAND dpkg-deb --info ${debs} EXPECT "Package: exosuit-workbench")
set(P ${WORK}/prefix)
check_run(NAME dpkg-deb-x COMMAND dpkg-deb -x ${debs} ${P})

set(required usr/bin/exosuit
    usr/share/applications/exosuit-workbench.desktop
    usr/share/metainfo/io.github.exosuit_workbench.metainfo.xml
    usr/share/icons/hicolor/scalable/apps/exosuit-workbench.svg
    usr/share/exosuit-workbench/catalogue/motors.json
    usr/share/exosuit-workbench/data/wbds/subjects.csv
    usr/share/exosuit-workbench/data/wbds/WBDS27walkO01Cmkr.txt)
if(EXPECT_GUI)
  list(APPEND required usr/bin/exosuit-workbench)
endif()
foreach(f ${required})
  if(NOT EXISTS ${P}/${f})
    message(FATAL_ERROR "package lacks ${f}")
  endif()
endforeach()

# Optional metadata validators (present when desktop-file-utils / appstream are installed).
find_program(DFV desktop-file-validate)
if(DFV)
  check_run(NAME desktop-file-validate
            COMMAND ${DFV} ${P}/usr/share/applications/exosuit-workbench.desktop)
endif()
find_program(ASC appstreamcli)
if(ASC)
  check_run(NAME appstreamcli COMMAND ${ASC} validate --no-net --pedantic
            ${P}/usr/share/metainfo/io.github.exosuit_workbench.metainfo.xml)
endif()

# Run from the prefix, with the build tree's data out of the way (cwd = WORK, no EXO_DATA_DIR).
unset(ENV{EXO_DATA_DIR})
unset(ENV{EXO_CATALOGUE})
check_run(NAME exosuit-version COMMAND ${P}/usr/bin/exosuit --version EXPECT "^exosuit [0-9]")
if(EXPECT_GUI)
  check_run(NAME workbench-version COMMAND ${P}/usr/bin/exosuit-workbench --version
            EXPECT "exosuit-workbench [0-9]")
endif()
set(data ${P}/usr/share/exosuit-workbench/data/wbds/WBDS27walkO01Cmkr.txt)
check_run(NAME exosuit-inspect COMMAND ${P}/usr/bin/exosuit inspect ${data} EXPECT "WBDS")
check_run(NAME exosuit-export COMMAND ${P}/usr/bin/exosuit export --subjects 27,28 --nstar 1
          --out ${WORK}/export EXPECT "catalogue ${P}/usr/share/exosuit-workbench/catalogue/motors.json")
if(NOT "${LAST_OUT}" MATCHES "2 subjects")
  message(FATAL_ERROR "export did not use the installed population")
endif()
foreach(f spec.json spec.csv pulleys.csv motor_profile.csv pulley_hip_R_m1.stl pulley_hip_R_m1.gltf)
  if(NOT EXISTS ${WORK}/export/${f})
    message(FATAL_ERROR "export did not write ${f}")
  endif()
endforeach()
message(STATUS "package test passed: ${debs}")
