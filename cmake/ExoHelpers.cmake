# Shared CMake helpers for Exosuit Workbench targets and tests.

# Compiler warnings (and, with EXO_WARNINGS_AS_ERRORS, errors) for one of our targets.
function(exo_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow=local
                         -Wno-deprecated-enum-enum-conversion)
  if(EXO_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(EXO_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                           -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# exo_add_test(NAME name SOURCES a.cpp ... [LIBS lib...] [LABELS label...] [GUI])
# One GoogleTest executable registered with CTest. Tests get EXO_SHARED_DATA pointing at the
# shared data folder and EXO_TEST_DATA at tests/data (our own small and broken files).
function(exo_add_test)
  cmake_parse_arguments(T "GUI" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${T_NAME} PRIVATE
    EXO_SHARED_DATA="${EXO_SHARED_DATA_DIR}"
    EXO_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
    EXO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  exo_warnings(${T_NAME})
  add_test(NAME ${T_NAME} COMMAND ${T_NAME} --gtest_brief=1)
  if(T_LABELS)
    set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABELS}")
  endif()
endfunction()

# exo_add_benchmark(NAME name SOURCES a.cpp ... [LIBS lib...])
function(exo_add_benchmark)
  cmake_parse_arguments(B "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${B_NAME} ${B_SOURCES})
  target_link_libraries(${B_NAME} PRIVATE ${B_LIBS} benchmark::benchmark)
  target_compile_definitions(${B_NAME} PRIVATE EXO_SHARED_DATA="${EXO_SHARED_DATA_DIR}"
                             EXO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  exo_warnings(${B_NAME})
endfunction()
