# File: bench/CMakeLists.txt
# Purpose: C++ benchmark binaries; each prints JSON on stdout. They time the rotation kernels as
# cgaprt::rotation compiles them (CGAPRT_EXTERN_KERNELS: linked, not recompiled per binary).
file(GLOB _bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(_src ${_bench_sources})
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(${_name} ${_src})
  target_link_libraries(${_name} PRIVATE cgaprt::runtime)
  target_compile_definitions(${_name} PRIVATE CGAPRT_EXTERN_KERNELS)
  target_compile_options(${_name} PRIVATE -O3 -fno-math-errno $<$<BOOL:${CGAPRT_NATIVE}>:-march=native>)
endforeach()
