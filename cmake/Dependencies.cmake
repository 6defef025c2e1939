# Third-party dependencies, all Debian 12 packages (see ../shared/DESIGN.md §3).
#
# What the libraries need (also installed with the package, so that find_package(duet)
# finds the same dependencies again) is in duetDependencies.cmake; the command's and the
# tests' own needs are here.

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)

include(${CMAKE_CURRENT_LIST_DIR}/duetDependencies.cmake)

if(DUET_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(Catch)
endif()

# The Python module (python/): Debian's interpreter by default (a pyenv or virtualenv
# python3 first on PATH does not see Debian's python3-numpy / python3-pytest), and
# pybind11 (pybind11-dev). DUET_PYTHON: ON (required), OFF, AUTO (when found).
set(DUET_PYTHON_ENABLED OFF)
if(NOT DUET_PYTHON STREQUAL "OFF")
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter of the Python module and its tests")
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    find_package(pybind11 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(DUET_PYTHON_ENABLED ON)
    message(STATUS "duet: Python module for ${Python3_EXECUTABLE} (pybind11 ${pybind11_VERSION})")
  elseif(DUET_PYTHON STREQUAL "ON")
    message(FATAL_ERROR "DUET_PYTHON=ON needs pybind11 (Debian pybind11-dev) and python3-dev")
  else()
    message(STATUS "duet: no Python module (pybind11 or the Python headers not found)")
  endif()
endif()
