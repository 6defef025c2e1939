# The installed package: install into a temporary prefix and build a consumer project
# against it with CMake and with pkg-config (run.sh). Needs the facade (duet::duet).
if(TARGET duet_facade)
  add_test(NAME install:consumer COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(install:consumer PROPERTIES LABELS "install" TIMEOUT 600)
endif()
