# File: tests/cpp/CMakeLists.txt
# Purpose: GoogleTest tests of the kernels and runtime, run by ctest.
find_package(GTest REQUIRED)
file(GLOB _test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(cgaprt_tests ${_test_sources})
target_link_libraries(cgaprt_tests PRIVATE cgaprt::runtime GTest::gtest_main)
# The kernels' vector paths (AVX staging transposes) as the runtime and bindings compile them.
target_compile_options(cgaprt_tests PRIVATE $<$<BOOL:${CGAPRT_NATIVE}>:-march=native>)
include(GoogleTest)
gtest_discover_tests(cgaprt_tests)
