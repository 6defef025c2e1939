# The layering of DESIGN §2, as tests: check_layering.py holds the rules and checks the
# link graph of this build and the #include lines of the library folders against them.
#
# The link graph is written at the end of configuration (a deferred call, so that every
# target of every directory exists by then) to duet-link-graph.txt in the build tree:
# one line per target, "name|type|LINK_LIBRARIES" (INTERFACE_LINK_LIBRARIES for
# interface libraries).
function(duet_layering_collect dir out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    duet_layering_collect(${sub} sub_targets)
    list(APPEND targets ${sub_targets})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()

function(duet_layering_write_graph file)
  duet_layering_collect(${CMAKE_SOURCE_DIR} targets)
  set(text "")
  foreach(t IN LISTS targets)
    get_target_property(type ${t} TYPE)
    if(type STREQUAL "UTILITY")
      continue()
    elseif(type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(deps ${t} INTERFACE_LINK_LIBRARIES)
    else()
      get_target_property(deps ${t} LINK_LIBRARIES)
    endif()
    if(NOT deps)
      set(deps "")
    endif()
    string(APPEND text "${t}|${type}|${deps}\n")
  endforeach()
  file(WRITE ${file} "${text}")
endfunction()

set(DUET_LINK_GRAPH ${CMAKE_BINARY_DIR}/duet-link-graph.txt)
# The arguments of a deferred call are expanded when it runs (in the top directory's
# scope), so the path is spelled out here through cmake_language(EVAL).
cmake_language(EVAL CODE "cmake_language(DEFER DIRECTORY [[${CMAKE_SOURCE_DIR}]] CALL duet_layering_write_graph [[${DUET_LINK_GRAPH}]])")

find_program(DUET_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT DUET_PYTHON3)
  find_program(DUET_PYTHON3 python3)
endif()
if(DUET_PYTHON3)
  add_test(NAME layering:rules
    COMMAND ${DUET_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py --graph ${DUET_LINK_GRAPH}
            --source ${PROJECT_SOURCE_DIR})
  add_test(NAME layering:self-test COMMAND ${DUET_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py --self-test)
  set_tests_properties(layering:rules layering:self-test PROPERTIES LABELS "layering")
endif()
