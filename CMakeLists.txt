cmake_minimum_required(VERSION 3.22)
project(duet VERSION 0.1.0 DESCRIPTION "Two-arm tabletop rearrangement planning" LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(DUET_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DUET_BUILD_TESTS "Build the test suite" ON)
option(DUET_BUILD_BENCH "Build the benchmark programs" ON)
# The Python module (python/, docs/python.md): AUTO builds it when pybind11 and the
# headers of the interpreter (Debian's /usr/bin/python3 by default) are found.
set(DUET_PYTHON AUTO CACHE STRING "Build the Python module: ON, OFF or AUTO (when pybind11 is found)")
set_property(CACHE DUET_PYTHON PROPERTY STRINGS ON OFF AUTO)
# Static libraries by default; -DBUILD_SHARED_LIBS=ON builds shared ones. Position-
# independent code either way, so that the static libraries link into the Python module.
option(BUILD_SHARED_LIBS "Build shared libraries" OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

find_program(DUET_CCACHE ccache)
if(DUET_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${DUET_CCACHE})
endif()

if(DUET_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# libFuzzer targets (fuzz/, clang only): every library is instrumented for coverage and
# built with ASan + UBSan; only the fuzz programs link libFuzzer's main.
option(DUET_FUZZ "Build the libFuzzer targets under fuzz/ (clang)" OFF)
if(DUET_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings as errors on our own code only; third-party headers come in as SYSTEM.
function(duet_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
  # GCC 12 reports false -Wrestrict errors inside libstdc++ for `"literal" + std::string`
  # at -O2 (GCC bug 105651); the warning stays on for other compilers.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
endfunction()

# Where the shared benchmark data lives (../shared/data beside the project root).
set(DUET_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "Netlib/MIPLIB/TSPLIB data")

include(GNUInstallDirs)
include(cmake/Dependencies.cmake)
include(cmake/Install.cmake)

if(DUET_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(base)
add_subdirectory(milp)
add_subdirectory(geometry)
add_subdirectory(core)
add_subdirectory(scene)
add_subdirectory(planners)
add_subdirectory(check)
add_subdirectory(duet)
add_subdirectory(apps)
if(DUET_PYTHON_ENABLED)
  add_subdirectory(python)
endif()
if(DUET_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(DUET_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(DUET_FUZZ)
  add_subdirectory(fuzz)
endif()
duet_install_package()
