# File: runtime/CMakeLists.txt
# Purpose: the hand-written C++ in two libraries:
#   cgaprt::rotation  rotation paths (batched, packed matrix, Ivanic) and the generated rotation kernels
#                     compiled once, one translation unit per family, band count and scalar type;
#                     needs only the kernels and threads (no Embree, GLM or OpenEXR);
#   cgaprt::runtime   projection, image input, irradiance, the Embree PRT bake (links cgaprt::rotation).
find_package(Threads REQUIRED)
# -fno-math-errno: sqrt with errno blocks loop vectorisation (without it the batched kernels do not vectorise).
# -fno-trapping-math: the rotor part's selects (gimbal lock, dominant term) compute both arms; gcc
# if-converts them only when floating-point operations may be speculated, otherwise the per-set
# loop of _many keeps its control flow and stays scalar for n >= 4 (gcc -fopt-info-vec: "control
# flow in loop"; docs/generator-experiments.md, "Smaller choices"). Values are unchanged.
# -ffp-contract=off: no fused multiply-adds unless written, so every instruction-set level below
# rounds alike (rotation excepted: cgaprt_rotation_fp_flags). CGAPRT_NATIVE=ON (opt-in) builds
# for this machine's CPU only, with contraction allowed: fastest here, results may differ elsewhere.
set(_cgaprt_opt ${CGAPRT_OPTIMIZE} -fno-math-errno -fno-trapping-math)
# Instruction-set levels (x86-64 psABI levels; docs/portability.md): the C++ libraries cgaprt::rotation
# and cgaprt::runtime are built for CGAPRT_ISA_FLAGS_<primary level>; the Python extension is built once
# per level of CGAPRT_ISA_LEVELS and picks one at import (cgaprt/_core.py).
set(CGAPRT_ISA_FLAGS_baseline "")
set(CGAPRT_ISA_FLAGS_avx2 -march=x86-64-v3)
set(CGAPRT_ISA_FLAGS_avx512 -march=x86-64-v4)
set(CGAPRT_ISA_FLAGS_native -march=native)
if(CGAPRT_NATIVE)
  set(CGAPRT_ISA_LEVELS native)
  set(CGAPRT_ISA_FLAGS_native -march=native -ffp-contract=fast)
elseif(NOT CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set(CGAPRT_ISA_LEVELS baseline)
elseif(NOT DEFINED CGAPRT_ISA_LEVELS)
  set(CGAPRT_ISA_LEVELS baseline avx2 avx512)
endif()
set(CGAPRT_ISA_LEVELS ${CGAPRT_ISA_LEVELS} PARENT_SCOPE)
# The Python module's own translation units (the entry points of evaluation, projection and
# shading) are tuned for Haswell at avx2 and avx512. gcc's generic cost model left the 3-band batched
# evaluation's block loads scalar: 1.7x the -march=native time on a Zen 3 at avx2 (1.03x tuned), 1.95x
# on a Zen 4 at avx512 (0.99x tuned; gcc 12's -mtune=skylake-avx512 and icelake-server were 1.2-1.5x
# at 5-8 bands, double). The rotation library keeps generic tuning, where it measured faster (rotation
# rows 9% at the median, up to 1.75x; bench/bench_dispatch.py). Values do not change: gcc 12 fuses the
# same multiply-adds for both tunings (--param avoid-fma-max-bits is 0 for both).
set(CGAPRT_ENTRY_TUNE_avx2 -mtune=haswell PARENT_SCOPE)
set(CGAPRT_ENTRY_TUNE_avx512 -mtune=haswell PARENT_SCOPE)
foreach(_level ${CGAPRT_ISA_LEVELS})
  if(NOT DEFINED CGAPRT_ISA_FLAGS_${_level})
    message(FATAL_ERROR "cgaprt: CGAPRT_ISA_LEVELS: unknown level '${_level}' (baseline, avx2, avx512)")
  endif()
  set(CGAPRT_ISA_FLAGS_${_level} ${CGAPRT_ISA_FLAGS_${_level}} PARENT_SCOPE)
endforeach()
list(GET CGAPRT_ISA_LEVELS 0 _primary)
# The flags of the level cgaprt::rotation and cgaprt::runtime are built for (benchmarks, tests).
set(CGAPRT_PRIMARY_FLAGS ${CGAPRT_ISA_FLAGS_${_primary}} PARENT_SCOPE)
if(CGAPRT_NATIVE)
  set(_cgaprt_fp "")
else()
  set(_cgaprt_fp -ffp-contract=off)
endif()
set(CGAPRT_FP_FLAGS ${_cgaprt_fp} PARENT_SCOPE)

# kernel_instances.cpp.in holds the explicit instantiations of one (family, band count, type).
set(_instances)
foreach(_family sh_rotate sh_rotate_paper)
  foreach(_bands RANGE 1 ${CGAPRT_BANDS})
    foreach(_type float double)
      set(CGAPRT_INSTANCE_HEADER "${_family}${_bands}")
      string(TOUPPER "${_family}_${_bands}" CGAPRT_INSTANCE_MACRO)
      set(CGAPRT_INSTANCE_TYPE ${_type})
      set(_src ${CMAKE_CURRENT_BINARY_DIR}/instances/${_family}${_bands}_${_type}.cpp)
      configure_file(src/kernel_instances.cpp.in ${_src} @ONLY)
      list(APPEND _instances ${_src})
    endforeach()
  endforeach()
endforeach()

# gcc's RTL combiner, trying every combination of up to 4 instructions, took a third of the compile
# time of the straight-line kernels; combinations of 2 change a few addressing choices, and the
# rotation rows stay the same at the median (docs/generator-experiments.md, "Compile time").
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(${_instances} PROPERTIES COMPILE_OPTIONS "--param=max-combine-insns=2")
endif()

find_package(embree 3 CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
set(_runtime_sources src/envmap.cpp src/image_io.cpp src/irradiance.cpp src/mesh.cpp src/projection.cpp
    src/prt_bake.cpp src/prt_scene.cpp src/prt_shade.cpp src/sphere_samples.cpp)

# cgaprt_rotation<suffix> and cgaprt_runtime<suffix>, compiled with `flags`.
function(cgaprt_add_libraries suffix)
  set(_flags ${_cgaprt_opt} ${_cgaprt_fp} ${ARGN})
  add_library(cgaprt_rotation${suffix} STATIC src/sh_rotation_matrix.cpp src/ivanic.cpp src/parallel.cpp ${_instances})
  target_include_directories(cgaprt_rotation${suffix} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
  target_link_libraries(cgaprt_rotation${suffix} PUBLIC cgaprt::kernels Threads::Threads)
  target_compile_options(cgaprt_rotation${suffix} PRIVATE ${_flags} ${CGAPRT_ROTATION_FP_FLAGS})

  add_library(cgaprt_runtime${suffix} STATIC ${_runtime_sources})
  target_include_directories(cgaprt_runtime${suffix} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
  # stb_image is header-only in Debian's libstb-dev (/usr/include/stb).
  target_include_directories(cgaprt_runtime${suffix} PRIVATE /usr/include/stb)
  target_link_libraries(cgaprt_runtime${suffix} PUBLIC cgaprt_rotation${suffix} cgaprt::kernels glm::glm Threads::Threads
                                                PRIVATE embree OpenEXR::OpenEXR)
  target_compile_options(cgaprt_runtime${suffix} PRIVATE ${_flags})
endfunction()

# Rotation (cgaprt::rotation) fuses a*b+c into one rounding where the level has FMA: faster
# (docs/portability.md), and rounds differently from baseline, within a tested bound. The runtime (projection,
# bake, shading) never fuses, so the baked transfer is bit-identical at every level (the rule:
# docs/portability.md).
function(cgaprt_rotation_fp_flags level out)
  if(NOT CGAPRT_NATIVE AND level MATCHES "^(avx2|avx512)$")
    set(${out} -ffp-contract=fast PARENT_SCOPE)
  else()
    set(${out} "" PARENT_SCOPE)
  endif()
endfunction()

cgaprt_rotation_fp_flags(${_primary} CGAPRT_ROTATION_FP_FLAGS)
# For code that inlines the rotation kernels and should round as cgaprt::rotation does (bench_rotate).
set(CGAPRT_PRIMARY_ROTATION_FP_FLAGS ${CGAPRT_ROTATION_FP_FLAGS} PARENT_SCOPE)
cgaprt_add_libraries("" ${CGAPRT_ISA_FLAGS_${_primary}})
add_library(cgaprt::rotation ALIAS cgaprt_rotation)
add_library(cgaprt::runtime ALIAS cgaprt_runtime)
set_target_properties(cgaprt_rotation PROPERTIES EXPORT_NAME rotation)
set_target_properties(cgaprt_runtime PROPERTIES EXPORT_NAME runtime)
if(CGAPRT_BUILD_PYTHON)
  foreach(_level ${CGAPRT_ISA_LEVELS})
    if(NOT _level STREQUAL _primary)
      cgaprt_rotation_fp_flags(${_level} CGAPRT_ROTATION_FP_FLAGS)
      cgaprt_add_libraries("_${_level}" ${CGAPRT_ISA_FLAGS_${_level}})
    endif()
  endforeach()
endif()
