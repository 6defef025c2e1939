# Installation: headers, libraries, the `duet` command, a CMake package (duetConfig.cmake:
# find_package(duet) gives duet::duet and the per-layer targets duet::base, duet::milp,
# duet::geometry, duet::core, duet::scene, duet::check, duet::planners) and a pkg-config
# file (duet.pc).
#
#   duet_library(<target> <short>)  in each folder: the ALIAS duet::<short>, the export
#                                   name, and its include/ tree installed
#   duet_install_package()          once, at the end of the root CMakeLists
include(CMakePackageConfigHelpers)

set(DUET_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/duet CACHE STRING "Where duetConfig.cmake is installed")
if(BUILD_SHARED_LIBS)
  # The installed command finds the installed shared libraries.
  set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()

function(duet_library target short)
  add_library(duet::${short} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${short})
  set_property(GLOBAL APPEND PROPERTY DUET_INSTALL_TARGETS ${target})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

function(duet_install_package)
  get_property(targets GLOBAL PROPERTY DUET_INSTALL_TARGETS)
  install(TARGETS ${targets} EXPORT duetTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  if(TARGET duet)
    install(TARGETS duet RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
  install(EXPORT duetTargets NAMESPACE duet:: DESTINATION ${DUET_INSTALL_CMAKEDIR})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/duetConfig.cmake.in
    ${PROJECT_BINARY_DIR}/duetConfig.cmake INSTALL_DESTINATION ${DUET_INSTALL_CMAKEDIR})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/duetConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/duetConfig.cmake ${PROJECT_BINARY_DIR}/duetConfigVersion.cmake
                ${PROJECT_SOURCE_DIR}/cmake/duetDependencies.cmake
          DESTINATION ${DUET_INSTALL_CMAKEDIR})

  # pkg-config: the libraries from the top layer down, then the third-party ones.
  set(order duet_facade duet_planners duet_check duet_scene duet_core duet_geometry duet_milp duet_base)
  set(libs "")
  foreach(t IN LISTS order)
    if(t IN_LIST targets)
      string(APPEND libs " -l${t}")
    endif()
  endforeach()
  set(DUET_PC_LIBS "${libs}")
  configure_file(${PROJECT_SOURCE_DIR}/cmake/duet.pc.in ${PROJECT_BINARY_DIR}/duet.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/duet.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endfunction()
