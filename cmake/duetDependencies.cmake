# The third-party libraries duet's libraries use (Debian 12 packages; ../shared/DESIGN.md
# §3). Included by the build (cmake/Dependencies.cmake) and, installed beside
# duetConfig.cmake, by find_package(duet): the static libraries' private dependencies
# must be found again where they are linked.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)

# SuiteSparse 5.x ships no CMake config: find headers and libraries by hand.
find_path(DUET_SUITESPARSE_INCLUDE_DIR NAMES klu.h umfpack.h PATH_SUFFIXES suitesparse REQUIRED)
foreach(lib klu amd colamd btf umfpack suitesparseconfig)
  string(TOUPPER ${lib} LIBU)
  find_library(DUET_${LIBU}_LIBRARY NAMES ${lib} REQUIRED)
  if(NOT TARGET SuiteSparse::${lib})
    add_library(SuiteSparse::${lib} UNKNOWN IMPORTED)
    set_target_properties(SuiteSparse::${lib} PROPERTIES
      IMPORTED_LOCATION "${DUET_${LIBU}_LIBRARY}"
      INTERFACE_INCLUDE_DIRECTORIES "${DUET_SUITESPARSE_INCLUDE_DIR}")
  endif()
endforeach()
get_target_property(duet_klu_deps SuiteSparse::klu INTERFACE_LINK_LIBRARIES)
if(NOT duet_klu_deps)  # once, however often this file is included
  target_link_libraries(SuiteSparse::klu INTERFACE SuiteSparse::amd SuiteSparse::colamd SuiteSparse::btf SuiteSparse::suitesparseconfig)
  target_link_libraries(SuiteSparse::umfpack INTERFACE SuiteSparse::amd SuiteSparse::suitesparseconfig)
endif()

# LEMON 1.3 (weighted perfect matching) ships a config file with variables only.
find_package(lemon CONFIG REQUIRED)
if(NOT TARGET LEMON::lemon)
  add_library(LEMON::lemon UNKNOWN IMPORTED)
  set_target_properties(LEMON::lemon PROPERTIES
    IMPORTED_LOCATION "${LEMON_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${LEMON_INCLUDE_DIRS}")
endif()

# CGAL 5.5 is header-only; it needs GMP/MPFR for the exact kernel. Link
# CGAL::CGAL PRIVATE and include CGAL headers only in the few .cpp files
# that need them (see DESIGN.md §2: a CGAL translation unit is expensive).
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL REQUIRED)

# Arm collision: Bullet's double-precision build only (never mix with the float
# libraries); its headers appear in geometry/src/arm_collision.cpp only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)

# Smoothing's trajectory NLP (planners/src/smoothing_ipopt.cpp only): Ipopt 3.11.
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

# Inverse kinematics: NLopt (nlopt.hpp is a header-only C++ wrapper of the C
# library). Debian ships two config files for the package name NLopt, one making
# NLopt::nlopt and one NLopt::nlopt_cxx (the same API built as C++); which one
# find_package meets first depends on the directory order, so accept either.
find_package(NLopt 2.7 CONFIG REQUIRED)
if(NOT TARGET NLopt::nlopt)
  if(NOT TARGET NLopt::nlopt_cxx)
    message(FATAL_ERROR "NLopt found at ${NLopt_DIR} but it defines neither NLopt::nlopt nor NLopt::nlopt_cxx")
  endif()
  add_library(NLopt::nlopt INTERFACE IMPORTED)
  set_target_properties(NLopt::nlopt PROPERTIES INTERFACE_LINK_LIBRARIES NLopt::nlopt_cxx)
endif()
