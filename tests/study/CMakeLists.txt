# Study subcommands of the toolkit (bin/softbond, post/softbond) on tiny
# specimens: one CTest entry per test file, run under Debian's Python with the
# executable of this build.
file(GLOB STUDY_TESTS RELATIVE ${CMAKE_CURRENT_LIST_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/test_*.py)
foreach(t IN LISTS STUDY_TESTS)
  get_filename_component(name ${t} NAME_WE)
  add_test(NAME study.${name}
           COMMAND /usr/bin/python3 -m unittest discover -v -s tests/study -p ${t}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(study.${name} PROPERTIES TIMEOUT 900
                       ENVIRONMENT "SOFTBOND_EXECUTABLE=$<TARGET_FILE:liggghts-softbond>;PYTHONPATH=${PROJECT_SOURCE_DIR}/post")
endforeach()
