# SPDX-License-Identifier: BSD-3-Clause
# Run at every build (cmake -P): writes BuildInfo.cpp with the current git revision, rewriting
# it only when something changed so that nothing recompiles needlessly.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY "${SOURCE_DIR}"
                OUTPUT_VARIABLE ISPH_GIT_HASH OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR ISPH_GIT_HASH STREQUAL "")
  set(ISPH_GIT_HASH "unknown")
else()
  execute_process(COMMAND git status --porcelain --untracked-files=no WORKING_DIRECTORY "${SOURCE_DIR}"
                  OUTPUT_VARIABLE dirty OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT dirty STREQUAL "")
    set(ISPH_GIT_HASH "${ISPH_GIT_HASH}-dirty")
  endif()
endif()
configure_file("${SOURCE_DIR}/src/BuildInfo.cpp.in" "${OUTPUT}" @ONLY)
