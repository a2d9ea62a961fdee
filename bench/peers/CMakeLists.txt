# File: bench/peers/CMakeLists.txt
# Purpose: bench_peers, cgaprt beside DirectXMath's SHMath and google/spherical-harmonics in one
# binary; its own project (configured by bench/peers/run.sh), so the peers' sources, fetched outside
# this repository, never enter the main build. cgaprt is the repository's own build (add_subdirectory),
# linked and compiled as bench/CMakeLists.txt does its benches: cgaprt::rotation with
# CGAPRT_EXTERN_KERNELS, and -O3 -fno-math-errno plus the level's floating-point and ISA flags,
# which the peers' sources get too.
#   -DPEERS_DIRECTXMATH=DIR  a DirectXMath checkout (Inc/, SHMath/); empty: those rows skipped
#   -DPEERS_GOOGLE_SH=DIR    a google/spherical-harmonics checkout (sh/), with Debian's libeigen3-dev
#   cgaprt's own options (CGAPRT_NATIVE, CGAPRT_ISA_LEVELS) choose the level, as for bench/.
cmake_minimum_required(VERSION 3.20)
project(cgaprt_peers LANGUAGES CXX)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(PEERS_DIRECTXMATH "" CACHE PATH "DirectXMath source folder (empty: skip its rows)")
set(PEERS_GOOGLE_SH "" CACHE PATH "google/spherical-harmonics source folder (empty: skip its rows)")

get_filename_component(_root ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
set(CGAPRT_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(CGAPRT_BUILD_BENCH OFF CACHE BOOL "" FORCE)
add_subdirectory(${_root} cgaprt EXCLUDE_FROM_ALL)
# The flags bench/CMakeLists.txt gives the benches, read from cgaprt's own scope.
get_directory_property(_fp DIRECTORY ${_root} DEFINITION CGAPRT_FP_FLAGS)
get_directory_property(_isa DIRECTORY ${_root} DEFINITION CGAPRT_PRIMARY_FLAGS)
set(_flags -O3 -fno-math-errno ${_fp} ${_isa})
string(REPLACE ";" " " _flags_text "${_flags}")

add_executable(bench_peers bench_peers.cpp)
target_include_directories(bench_peers PRIVATE ${_root}/bench)
target_link_libraries(bench_peers PRIVATE cgaprt::rotation)
target_compile_definitions(bench_peers PRIVATE CGAPRT_EXTERN_KERNELS "PEERS_FLAGS=\"${_flags_text}\"")
target_compile_options(bench_peers PRIVATE ${_flags})

if(PEERS_DIRECTXMATH)
  if(NOT EXISTS ${PEERS_DIRECTXMATH}/SHMath/DirectXSH.cpp OR NOT EXISTS ${PEERS_DIRECTXMATH}/Inc/DirectXMath.h)
    message(FATAL_ERROR "bench/peers: PEERS_DIRECTXMATH=${PEERS_DIRECTXMATH}: no SHMath/DirectXSH.cpp or Inc/DirectXMath.h there")
  endif()
  # sal/: the annotation macros DirectXMath needs outside Windows, defined away (sal/sal.h).
  add_library(peer_directxmath STATIC peer_directxmath.cpp ${PEERS_DIRECTXMATH}/SHMath/DirectXSH.cpp)
  target_include_directories(peer_directxmath PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/sal
                             ${PEERS_DIRECTXMATH}/Inc ${PEERS_DIRECTXMATH}/SHMath)
  target_compile_options(peer_directxmath PRIVATE ${_flags} -Wno-ignored-attributes)
  target_link_libraries(bench_peers PRIVATE peer_directxmath)
  target_compile_definitions(bench_peers PRIVATE PEERS_DIRECTXMATH)
endif()

if(PEERS_GOOGLE_SH)
  if(NOT EXISTS ${PEERS_GOOGLE_SH}/sh/spherical_harmonics.cc)
    message(FATAL_ERROR "bench/peers: PEERS_GOOGLE_SH=${PEERS_GOOGLE_SH}: no sh/spherical_harmonics.cc there")
  endif()
  find_package(Eigen3 3.3 CONFIG REQUIRED)
  # NDEBUG: the library's CHECKs compiled out, as in a release build of it.
  add_library(peer_google STATIC peer_google.cpp ${PEERS_GOOGLE_SH}/sh/spherical_harmonics.cc)
  target_include_directories(peer_google PRIVATE ${PEERS_GOOGLE_SH})
  target_link_libraries(peer_google PRIVATE Eigen3::Eigen)
  target_compile_definitions(peer_google PRIVATE NDEBUG)
  target_compile_options(peer_google PRIVATE ${_flags})
  target_link_libraries(bench_peers PRIVATE peer_google)
  target_compile_definitions(bench_peers PRIVATE PEERS_GOOGLE_SH)
endif()
