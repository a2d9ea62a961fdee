# File: python/CMakeLists.txt
# Purpose: the private extension cgaprt._core (one build per instruction-set level) and the pure-Python
# parts of the wheel.
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)
file(GLOB _binding_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bindings/*.cpp)
# pybind11 links Release modules with -flto unless told otherwise; that recompiled every binding
# serially in the final link (9 s at the end of a 4-minute build). The kernels live in
# cgaprt::rotation and never took part in it, so the bindings are compiled the ordinary way.
if(NOT DEFINED CMAKE_INTERPROCEDURAL_OPTIMIZATION)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
endif()
# One extension per instruction-set level (runtime/CMakeLists.txt), cgaprt._core_<level>, each linking
# the runtime built for that level; cgaprt/_core.py imports the best one the CPU runs (or CGAPRT_ISA).
list(GET CGAPRT_ISA_LEVELS 0 _primary)
# The glue units hold argument checks and calls into cgaprt::runtime, and no kernel, loop or
# level-specific code (their headers declare, they do not define), so they are compiled once, for the
# primary level, and linked into every level's module: 60 CPU-seconds less of a CI build.
set(_glue_sources ${CMAKE_CURRENT_SOURCE_DIR}/bindings/bind_prt.cpp ${CMAKE_CURRENT_SOURCE_DIR}/bindings/bind_envmap.cpp)
list(REMOVE_ITEM _binding_sources ${_glue_sources})
add_library(cgaprt_python_glue OBJECT ${_glue_sources})
target_link_libraries(cgaprt_python_glue PRIVATE pybind11::module cgaprt::runtime)
set_target_properties(cgaprt_python_glue PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_compile_options(cgaprt_python_glue PRIVATE ${CGAPRT_OPTIMIZE} -fno-math-errno ${CGAPRT_FP_FLAGS} ${CGAPRT_PRIMARY_FLAGS})
foreach(_level ${CGAPRT_ISA_LEVELS})
  set(_module _core_${_level})
  pybind11_add_module(${_module} ${_binding_sources} $<TARGET_OBJECTS:cgaprt_python_glue>)
  target_compile_definitions(${_module} PRIVATE CGAPRT_MODULE_NAME=${_module} CGAPRT_ISA_LEVEL="${_level}")
  if(_level STREQUAL _primary)
    target_link_libraries(${_module} PRIVATE cgaprt::runtime)
  else()
    target_link_libraries(${_module} PRIVATE cgaprt_runtime_${_level})
  endif()
  target_compile_options(${_module} PRIVATE ${CGAPRT_OPTIMIZE} -fno-math-errno ${CGAPRT_FP_FLAGS} ${CGAPRT_ISA_FLAGS_${_level}}
                         ${CGAPRT_ENTRY_TUNE_${_level}})
  install(TARGETS ${_module} DESTINATION .)
endforeach()
pybind11_add_module(_cpu cpu_levels.cpp)
install(TARGETS _cpu DESTINATION .)
# The compiler and its inputs install as cgaprt/generator, cgaprt/templates, cgaprt/specs, so that
# generator/../templates resolves the same way in the repository and in site-packages.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/generator/ DESTINATION generator PATTERN __pycache__ EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/templates/ DESTINATION templates)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/specs/ DESTINATION specs)
install(FILES ${PROJECT_SOURCE_DIR}/VERSION DESTINATION .)
install(DIRECTORY ${CGAPRT_GLSL_DIR}/ DESTINATION glsl)
install(DIRECTORY ${CGAPRT_WGSL_DIR}/ DESTINATION wgsl)
install(DIRECTORY ${CGAPRT_HLSL_DIR}/ DESTINATION hlsl)
