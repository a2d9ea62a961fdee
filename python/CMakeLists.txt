# File: python/CMakeLists.txt
# Purpose: the private extension cgaprt._core and the pure-Python parts of the wheel.
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)
file(GLOB _binding_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bindings/*.cpp)
# pybind11 links Release modules with -flto unless told otherwise; that recompiled every binding
# serially in the final link (9 s at the end of a 4-minute build). The kernels live in
# cgaprt::rotation and never took part in it, so the bindings are compiled the ordinary way.
if(NOT DEFINED CMAKE_INTERPROCEDURAL_OPTIMIZATION)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
endif()
pybind11_add_module(_core ${_binding_sources})
target_link_libraries(_core PRIVATE cgaprt::runtime)
target_compile_options(_core PRIVATE -O3 -fno-math-errno $<$<BOOL:${CGAPRT_NATIVE}>:-march=native>)
install(TARGETS _core DESTINATION .)
# The compiler and its inputs install as cgaprt/generator, cgaprt/templates, cgaprt/specs, so that
# generator/../templates resolves the same way in the repository and in site-packages.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/generator/ DESTINATION generator PATTERN __pycache__ EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/templates/ DESTINATION templates)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/specs/ DESTINATION specs)
install(DIRECTORY ${CGAPRT_GLSL_DIR}/ DESTINATION glsl)
