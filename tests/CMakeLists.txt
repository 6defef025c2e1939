# Test suites, one folder per module. Tests that read ../shared/data get the
# path through DUET_DATA_DIR and skip with a message where it is absent.
add_subdirectory(base)
add_subdirectory(milp)
add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(scene)
add_subdirectory(check)
add_subdirectory(planners)
add_subdirectory(duet)
add_subdirectory(apps)
add_subdirectory(layering)
add_subdirectory(install)
