# Tests of the example drivers (examples/*/run): Python unittest under
# Debian's Python, run against the freshly built executable.
file(GLOB EXAMPLE_TESTS RELATIVE ${CMAKE_CURRENT_LIST_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/test_*.py)
foreach(t IN LISTS EXAMPLE_TESTS)
  get_filename_component(name ${t} NAME_WE)
  add_test(NAME examples.${name}
           COMMAND /usr/bin/python3 -m unittest discover -v -s tests/examples -p ${t}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(examples.${name} PROPERTIES TIMEOUT 600
                       ENVIRONMENT "SOFTBOND_EXECUTABLE=$<TARGET_FILE:liggghts-softbond>")
endforeach()
