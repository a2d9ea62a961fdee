# File: CMakeLists.txt
# Purpose: top-level build; delegates to generated/ (kernels), runtime/, python/, tests/cpp, bench/.
cmake_minimum_required(VERSION 3.20)
# The version is written once, in the file VERSION (also read by pyproject.toml and the packages).
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/VERSION" _cgaprt_version LIMIT_COUNT 1)
project(cgaprt VERSION ${_cgaprt_version} LANGUAGES CXX)

option(CGAPRT_BUILD_PYTHON "Build the pybind11 extension cgaprt._core" OFF)
option(CGAPRT_BUILD_TESTS "Build GoogleTest tests (ctest)" ${PROJECT_IS_TOP_LEVEL})
option(CGAPRT_BUILD_BENCH "Build the C++ benchmark binaries" ${PROJECT_IS_TOP_LEVEL})
option(CGAPRT_NATIVE "Compile for the build machine's CPU only (-march=native; not portable, opt-in)" OFF)
# Kernels for 1..CGAPRT_BANDS bands (the committed generated/ holds CGAPRT_COMMITTED_BANDS; another value regenerates
# into the build tree). The environment variable of the same name sets the default (pip install).
# CGAPRT_COMMITTED_BANDS, the band count of generated/, is written once: DEFAULT_MAX_BANDS in
# generator/pipeline.py.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/generator/pipeline.py" _committed REGEX "^DEFAULT_MAX_BANDS = [0-9]+")
string(REGEX MATCH "[0-9]+" CGAPRT_COMMITTED_BANDS "${_committed}")
if(DEFINED ENV{CGAPRT_BANDS} AND NOT "$ENV{CGAPRT_BANDS}" STREQUAL "")
  set(_bands_default $ENV{CGAPRT_BANDS})
else()
  set(_bands_default ${CGAPRT_COMMITTED_BANDS})
endif()
set(CGAPRT_BANDS ${_bands_default} CACHE STRING "SH band counts 1..N to generate and build")
if(NOT CGAPRT_BANDS MATCHES "^[0-9]+$" OR CGAPRT_BANDS LESS 1 OR CGAPRT_BANDS GREATER 32)
  message(FATAL_ERROR "cgaprt: CGAPRT_BANDS='${CGAPRT_BANDS}' must be an integer in 1..32")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

# The optimisation level of the libraries and the extension: -O3 for use. CI's build at another band
# count checks values, not speed, at -O0: the generated kernels then compile about 5x faster.
set(CGAPRT_OPTIMIZE "-O3" CACHE STRING "Optimisation flag of the libraries and the Python extension")

# Sanitisers for every target (CI's job: -DCGAPRT_SANITIZE=address,undefined); errors are fatal.
set(CGAPRT_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list for every target (empty: none)")
# A sanitised build compiles at -O0, the extension too: the checks are the point, and optimising the
# instrumented code takes several times longer (the pybind11 bindings 4-5x; the straight-line kernels:
# docs/generator-experiments.md, "Smaller choices").
if(CGAPRT_SANITIZE)
  add_compile_options(-fsanitize=${CGAPRT_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=${CGAPRT_SANITIZE})
  set(CGAPRT_OPTIMIZE -O0)
endif()

add_subdirectory(generated)
add_subdirectory(runtime)
if(CGAPRT_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(CGAPRT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
endif()
if(CGAPRT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(NOT SKBUILD)
  include(cmake/install.cmake)
endif()
