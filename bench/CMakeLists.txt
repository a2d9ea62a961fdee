# File: bench/CMakeLists.txt
# Purpose: C++ benchmark binaries; each prints JSON on stdout. They time the rotation kernels as
# cgaprt::rotation compiles them (CGAPRT_EXTERN_KERNELS: linked, not recompiled per binary).
# The level and floating-point flags cgaprt::runtime was built with (runtime/CMakeLists.txt): configure
# with -DCGAPRT_ISA_LEVELS=avx2 to time the level the Python extension dispatches to on an AVX2 CPU,
# with -DCGAPRT_NATIVE=ON for -march=native.
set(_bench_flags -O3 -fno-math-errno ${CGAPRT_FP_FLAGS} ${CGAPRT_PRIMARY_FLAGS})
file(GLOB _bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
list(REMOVE_ITEM _bench_sources ${CMAKE_CURRENT_SOURCE_DIR}/bench_consumer.cpp)
# bench_sh_eval times header-only kernels, which an engine compiles in its own translation units:
# with the level's flags and the compiler's default contraction (gcc fuses at the FMA levels), not the
# library's -ffp-contract=off, which exists only to keep the bake bit-identical across levels; tuned
# as the Python module's entry points are (CGAPRT_ENTRY_TUNE_<level>, runtime/CMakeLists.txt).
list(GET CGAPRT_ISA_LEVELS 0 _bench_level)
set(_eval_flags -O3 -fno-math-errno ${CGAPRT_PRIMARY_FLAGS} ${CGAPRT_ENTRY_TUNE_${_bench_level}})
foreach(_src ${_bench_sources})
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(${_name} ${_src})
  target_link_libraries(${_name} PRIVATE cgaprt::runtime)
  target_compile_definitions(${_name} PRIVATE CGAPRT_EXTERN_KERNELS)
  if(_name STREQUAL "bench_sh_eval")
    target_compile_options(${_name} PRIVATE ${_eval_flags})
  elseif(_name STREQUAL "bench_rotate")
    # The single-set kernels are inlined here, not linked: compiled with the rotation library's
    # contraction (fused at the FMA levels), as its instances are. With the library's
    # -ffp-contract=off the 3-band exact single set took 1.10-1.18x the -march=native time at avx512.
    target_compile_options(${_name} PRIVATE ${_bench_flags} ${CGAPRT_PRIMARY_ROTATION_FP_FLAGS})
  else()
    target_compile_options(${_name} PRIVATE ${_bench_flags})
  endif()
endforeach()

# bench_consumer: its frame is built as an engine builds (-O3, -march=native, none of the library's
# float flags), its isolated reference (consumer_isolated.cpp) with the flags above.
add_library(bench_consumer_isolated OBJECT consumer_isolated.cpp)
target_link_libraries(bench_consumer_isolated PRIVATE cgaprt::rotation)
target_compile_definitions(bench_consumer_isolated PRIVATE CGAPRT_EXTERN_KERNELS)
target_compile_options(bench_consumer_isolated PRIVATE ${_bench_flags})
# Its header-only frame (consumer_header_only.cpp) with the same engine flags, every kernel compiled there.
# With CGAPRT_NATIVE the level's flags are -march=native alone (not the library's -ffp-contract=fast):
# the compiler's defaults plus -O3 -march=native, as an engine builds.
if(CGAPRT_NATIVE)
  set(_engine_flags -O3 -march=native)
else()
  set(_engine_flags -O3 ${CGAPRT_PRIMARY_FLAGS})
endif()
add_executable(bench_consumer bench_consumer.cpp consumer_header_only.cpp $<TARGET_OBJECTS:bench_consumer_isolated>)
target_link_libraries(bench_consumer PRIVATE cgaprt::rotation)
target_compile_options(bench_consumer PRIVATE ${_engine_flags})
