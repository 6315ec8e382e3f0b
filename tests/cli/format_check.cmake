# Checks every tracked *.cpp / *.hpp against the repository's .clang-format:
#   cmake -DSOURCE_DIR=<repo> [-DGIT=git] [-DCLANG_FORMAT=clang-format] -P format_check.cmake
# Prints "format_check skipped: ..." (the test's SKIP_REGULAR_EXPRESSION) when git,
# clang-format or the git work tree is missing; fails listing the files that need formatting.
if(NOT GIT)
  find_program(GIT git)
endif()
if(NOT CLANG_FORMAT)
  find_program(CLANG_FORMAT clang-format)
endif()
if(NOT GIT OR NOT CLANG_FORMAT)
  message("format_check skipped: git (${GIT}) or clang-format (${CLANG_FORMAT}) not found")
  return()
endif()
execute_process(COMMAND "${GIT}" -C "${SOURCE_DIR}" ls-files -- "*.cpp" "*.hpp"
                RESULT_VARIABLE rc OUTPUT_VARIABLE files ERROR_QUIET
                OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT rc EQUAL 0)
  message("format_check skipped: ${SOURCE_DIR} is not a git work tree")
  return()
endif()
string(REPLACE "\n" ";" files "${files}")
set(present "")
foreach(f IN LISTS files)
  if(EXISTS "${SOURCE_DIR}/${f}")  # skip files deleted in the work tree, not yet committed
    list(APPEND present "${f}")
  endif()
endforeach()
list(LENGTH present count)
# One clang-format run over all files; it names each unformatted file in its diagnostics
# ("path:line:col: error: code should be clang-formatted").
execute_process(COMMAND "${CLANG_FORMAT}" --dry-run -Werror --style=file ${present}
                WORKING_DIRECTORY "${SOURCE_DIR}" RESULT_VARIABLE frc OUTPUT_QUIET
                ERROR_VARIABLE diag)
set(bad "")
string(REGEX MATCHALL "[^\n:]+:[0-9]+:[0-9]+: (error|warning)" hits "${diag}")
foreach(h IN LISTS hits)
  string(REGEX REPLACE ":[0-9]+:[0-9]+: (error|warning)$" "" f "${h}")
  list(APPEND bad "${f}")
endforeach()
list(REMOVE_DUPLICATES bad)
if(NOT frc EQUAL 0 AND NOT bad)
  message(FATAL_ERROR "clang-format failed (exit ${frc}):\n${diag}")
endif()
list(LENGTH bad nbad)
if(nbad GREATER 0)
  list(JOIN bad "\n  " shown)
  message(FATAL_ERROR "${nbad} of ${count} files are not clang-formatted "
                      "(run clang-format -i on them):\n  ${shown}")
endif()
message(STATUS "format_check: ${count} files clang-formatted")
