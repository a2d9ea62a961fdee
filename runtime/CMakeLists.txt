# File: runtime/CMakeLists.txt
# Purpose: the hand-written C++ in two libraries:
#   cgaprt::rotation  rotation paths (batched, packed matrix, Ivanic) and the generated rotation kernels
#                     compiled once, one translation unit per family, band count and scalar type;
#                     needs only the kernels and threads (no Embree, GLM or OpenEXR);
#   cgaprt::runtime   projection, image input, irradiance, the Embree PRT bake (links cgaprt::rotation).
find_package(Threads REQUIRED)
# -fno-math-errno: sqrt with errno blocks loop vectorisation (measured: without it the batched kernels do not vectorise).
# A sanitised build (CGAPRT_SANITIZE) compiles at -O0: the checks are the point, and optimising the
# instrumented straight-line kernels took 4x longer (sh_rotate4 float: 1.6 s at -O0, 5.9 s at -O1,
# with -g1; full -g tripled that again).
if(CGAPRT_SANITIZE)
  set(_cgaprt_level -O0)
else()
  set(_cgaprt_level -O3)
endif()
# -fno-trapping-math: the rotor part's selects (gimbal lock, dominant term) compute both arms; gcc
# if-converts them only when floating-point operations may be speculated, otherwise the per-set
# loop of _many keeps its control flow and stays scalar for n >= 4 (gcc -fopt-info-vec: "control
# flow in loop"; bench_rotate exact_batch_a at n = 4 measured 44-87 ns scalar, not 6). Values are unchanged.
set(_cgaprt_opt ${_cgaprt_level} -fno-math-errno -fno-trapping-math $<$<BOOL:${CGAPRT_NATIVE}>:-march=native>)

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

add_library(cgaprt_rotation STATIC src/sh_rotation_matrix.cpp src/ivanic.cpp src/parallel.cpp ${_instances})
add_library(cgaprt::rotation ALIAS cgaprt_rotation)
set_target_properties(cgaprt_rotation PROPERTIES EXPORT_NAME rotation)
target_include_directories(cgaprt_rotation PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(cgaprt_rotation PUBLIC cgaprt::kernels Threads::Threads)
target_compile_options(cgaprt_rotation PRIVATE ${_cgaprt_opt})

find_package(embree 3 CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
set(_runtime_sources src/envmap.cpp src/image_io.cpp src/irradiance.cpp src/mesh.cpp src/projection.cpp
    src/prt_bake.cpp src/prt_scene.cpp src/prt_shade.cpp src/sphere_samples.cpp)
add_library(cgaprt_runtime STATIC ${_runtime_sources})
add_library(cgaprt::runtime ALIAS cgaprt_runtime)
set_target_properties(cgaprt_runtime PROPERTIES EXPORT_NAME runtime)
target_include_directories(cgaprt_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
# stb_image is header-only in Debian's libstb-dev (/usr/include/stb).
target_include_directories(cgaprt_runtime PRIVATE /usr/include/stb)
target_link_libraries(cgaprt_runtime PUBLIC cgaprt::rotation cgaprt::kernels glm::glm Threads::Threads
                                     PRIVATE embree OpenEXR::OpenEXR)
target_compile_options(cgaprt_runtime PRIVATE ${_cgaprt_opt})
