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
