# Writes ${OUT} with `#define DUET_GIT_DESCRIBE "..."` (git describe --always --dirty of
# ${SRC}, or "unknown"). Run at every build (script mode); the file is only rewritten when
# its text changes, so an unchanged tree recompiles nothing.
cmake_minimum_required(VERSION 3.22)
set(describe "unknown")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS "${SRC}/.git")
  execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SRC}" describe --always --dirty
                  OUTPUT_VARIABLE out RESULT_VARIABLE rc ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(rc EQUAL 0 AND NOT out STREQUAL "")
    set(describe "${out}")
  endif()
endif()
set(text "#pragma once\n#define DUET_GIT_DESCRIBE \"${describe}\"\n")
set(old "")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
