# The toolkit's tests (post/softbond, importable with post/ on PYTHONPATH) run under Debian's Python (numpy, matplotlib) and
# ParaView's pvbatch; one CTest entry per test file.  test_point_contact.py compares the
# Python point-contact stiffness with the C++ header's, printed by point_contact_values.
file(GLOB POST_TESTS RELATIVE ${CMAKE_CURRENT_LIST_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/test_*.py)
foreach(t IN LISTS POST_TESTS)
  get_filename_component(name ${t} NAME_WE)
  add_test(NAME post.${name}
           COMMAND /usr/bin/python3 -m unittest discover -v -s tests/post -p ${t}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(post.${name} PROPERTIES TIMEOUT 600
                       ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/post;SOFTBOND_POINT_CONTACT_VALUES=$<TARGET_FILE:point_contact_values>")
endforeach()
