# File: tests/cpp/CMakeLists.txt
# Purpose: GoogleTest tests of the kernels and runtime, run by ctest.
find_package(GTest REQUIRED)
file(GLOB _test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(cgaprt_tests ${_test_sources})
target_link_libraries(cgaprt_tests PRIVATE cgaprt::runtime GTest::gtest_main)
# The rotation kernels as the library compiled them (cgaprt::rotation's instance translation units),
# with the level and floating-point flags the library was built with (runtime/CMakeLists.txt).
target_compile_definitions(cgaprt_tests PRIVATE CGAPRT_EXTERN_KERNELS)
target_compile_options(cgaprt_tests PRIVATE ${CGAPRT_FP_FLAGS} ${CGAPRT_PRIMARY_FLAGS})
include(GoogleTest)
gtest_discover_tests(cgaprt_tests)
