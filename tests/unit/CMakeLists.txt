# Unit tests of the header-only softbond physics (contact_models/physics). No LIGGGHTS needed.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB SOFTBOND_UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/test_*.cpp)
add_executable(softbond_unit_tests ${SOFTBOND_UNIT_TEST_SOURCES})
target_include_directories(softbond_unit_tests PRIVATE
                           ${CMAKE_CURRENT_LIST_DIR}/../../contact_models
                           ${CMAKE_CURRENT_LIST_DIR})
target_compile_features(softbond_unit_tests PRIVATE cxx_std_17)
target_compile_options(softbond_unit_tests PRIVATE -fopenmp-simd -fno-trapping-math ${SOFTBOND_WARNINGS})
target_link_libraries(softbond_unit_tests PRIVATE GTest::gtest_main)
gtest_discover_tests(softbond_unit_tests)

# The point-contact stiffnesses of physics/point_contact.h for given radii, read by the
# Python statement of the same rule's test (tests/post/test_point_contact.py).
add_executable(point_contact_values ${CMAKE_CURRENT_LIST_DIR}/point_contact_values.cpp)
target_include_directories(point_contact_values PRIVATE ${CMAKE_CURRENT_LIST_DIR}/../../contact_models)
target_compile_features(point_contact_values PRIVATE cxx_std_17)
target_compile_options(point_contact_values PRIVATE ${SOFTBOND_WARNINGS})
