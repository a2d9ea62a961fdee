# File: generated/CMakeLists.txt
# Purpose: cgaprt::kernels, the generated headers (header-only, no dependencies). The committed ones
# hold 1..CGAPRT_COMMITTED_BANDS bands; CGAPRT_BANDS=N (another band count) generates 1..N into the build tree at configure
# time. Top-level builds also regenerate generated/ when a spec, template or generator source changes.
add_library(cgaprt_kernels INTERFACE)
add_library(cgaprt::kernels ALIAS cgaprt_kernels)
set_target_properties(cgaprt_kernels PROPERTIES EXPORT_NAME kernels)
target_compile_features(cgaprt_kernels INTERFACE cxx_std_14)

# The generator's Python: the one given, else the repository's .venv, else the first python3 found.
if(NOT Python3_EXECUTABLE AND Python_EXECUTABLE)  # scikit-build-core's (the build environment)
  set(Python3_EXECUTABLE ${Python_EXECUTABLE})
elseif(NOT Python3_EXECUTABLE AND EXISTS ${PROJECT_SOURCE_DIR}/.venv/bin/python)
  set(Python3_EXECUTABLE ${PROJECT_SOURCE_DIR}/.venv/bin/python)
endif()

# Sets _cgaprt_gen_missing to the first generator dependency that `Python3_EXECUTABLE` cannot import.
function(cgaprt_check_generator_python)
  set(_missing "")
  if(NOT Python3_EXECUTABLE)
    find_package(Python3 COMPONENTS Interpreter QUIET)
  endif()
  if(NOT Python3_EXECUTABLE)
    set(_missing "python3 (not found)")
  else()
    foreach(_module numpy sympy jinja2)
      execute_process(COMMAND ${Python3_EXECUTABLE} -c "import ${_module}" RESULT_VARIABLE _rc
                      OUTPUT_QUIET ERROR_QUIET)
      if(NOT _rc EQUAL 0)
        set(_missing "${_module}")
        break()
      endif()
    endforeach()
  endif()
  set(_cgaprt_gen_missing "${_missing}" PARENT_SCOPE)
  set(Python3_EXECUTABLE "${Python3_EXECUTABLE}" PARENT_SCOPE)
endfunction()

set(_gen_fix "pass -DPython3_EXECUTABLE=/path/to/python with numpy, sympy and jinja2 (e.g. the .venv of scripts/install-debian.sh, or: pip install numpy sympy jinja2)")
if(CGAPRT_BANDS EQUAL CGAPRT_COMMITTED_BANDS)
  set(CGAPRT_KERNEL_DIR ${CMAKE_CURRENT_SOURCE_DIR}/cpp)
  set(CGAPRT_GLSL_DIR ${CMAKE_CURRENT_SOURCE_DIR}/glsl)
  set(CGAPRT_WGSL_DIR ${CMAKE_CURRENT_SOURCE_DIR}/wgsl)
  set(CGAPRT_HLSL_DIR ${CMAKE_CURRENT_SOURCE_DIR}/hlsl)
else()
  cgaprt_check_generator_python()
  if(_cgaprt_gen_missing)
    message(FATAL_ERROR "cgaprt: CGAPRT_BANDS=${CGAPRT_BANDS} regenerates the kernels, but ${Python3_EXECUTABLE} cannot import ${_cgaprt_gen_missing}: ${_gen_fix}")
  endif()
  set(_out ${CMAKE_BINARY_DIR}/cgaprt-generated)
  message(STATUS "cgaprt: generating kernels for 1..${CGAPRT_BANDS} bands into ${_out}")
  file(GLOB _specs ${PROJECT_SOURCE_DIR}/specs/*.cga)
  execute_process(COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/cgaprt-gen ${_specs} --out ${_out} --bands ${CGAPRT_BANDS}
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} RESULT_VARIABLE _rc)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "cgaprt: generating kernels for CGAPRT_BANDS=${CGAPRT_BANDS} failed (see above)")
  endif()
  set(CGAPRT_KERNEL_DIR ${_out}/cpp)
  set(CGAPRT_GLSL_DIR ${_out}/glsl)
  set(CGAPRT_WGSL_DIR ${_out}/wgsl)
  set(CGAPRT_HLSL_DIR ${_out}/hlsl)
endif()
set(CGAPRT_KERNEL_DIR ${CGAPRT_KERNEL_DIR} PARENT_SCOPE)
set(CGAPRT_GLSL_DIR ${CGAPRT_GLSL_DIR} PARENT_SCOPE)
set(CGAPRT_WGSL_DIR ${CGAPRT_WGSL_DIR} PARENT_SCOPE)
set(CGAPRT_HLSL_DIR ${CGAPRT_HLSL_DIR} PARENT_SCOPE)
target_include_directories(cgaprt_kernels INTERFACE
  $<BUILD_INTERFACE:${CGAPRT_KERNEL_DIR}> $<INSTALL_INTERFACE:include>)

option(CGAPRT_REGENERATE "Regenerate generated/ when specs, templates or the generator change" ${PROJECT_IS_TOP_LEVEL})
if(CGAPRT_REGENERATE AND NOT SKBUILD AND CGAPRT_BANDS EQUAL CGAPRT_COMMITTED_BANDS)
  cgaprt_check_generator_python()
  if(_cgaprt_gen_missing)
    # The committed headers are used as they are; only editing specs or templates needs the generator.
    message(STATUS "cgaprt: not regenerating generated/ on changes (${Python3_EXECUTABLE} cannot import ${_cgaprt_gen_missing}); to enable, ${_gen_fix}")
  else()
    file(GLOB_RECURSE _gen_inputs CONFIGURE_DEPENDS
      ${PROJECT_SOURCE_DIR}/specs/* ${PROJECT_SOURCE_DIR}/templates/* ${PROJECT_SOURCE_DIR}/generator/*.py)
    set(_stamp ${CMAKE_CURRENT_BINARY_DIR}/regenerated.stamp)
    add_custom_command(OUTPUT ${_stamp}
      COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/cgaprt-gen --regenerate
      COMMAND ${CMAKE_COMMAND} -E touch ${_stamp}
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
      DEPENDS ${_gen_inputs}
      COMMENT "cgaprt-gen: regenerating generated/ from specs")
    add_custom_target(cgaprt_regenerate ALL DEPENDS ${_stamp})
    add_dependencies(cgaprt_kernels cgaprt_regenerate)
  endif()
endif()
