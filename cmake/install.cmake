# File: cmake/install.cmake
# Purpose: install(EXPORT) so consumers can find_package(cgaprt CONFIG) and link cgaprt::kernels,
# cgaprt::rotation and cgaprt::runtime. Two export sets: kernels + rotation need nothing but threads;
# runtime needs Embree, GLM and OpenEXR, and is defined only where those are found.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/cgaprt)
install(TARGETS cgaprt_kernels cgaprt_rotation EXPORT cgaprtCoreTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS cgaprt_runtime EXPORT cgaprtRuntimeTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${CGAPRT_KERNEL_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/runtime/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${CGAPRT_GLSL_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/cgaprt/glsl)
install(DIRECTORY ${CGAPRT_WGSL_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/cgaprt/wgsl)
install(DIRECTORY ${CGAPRT_HLSL_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/cgaprt/hlsl)
install(EXPORT cgaprtCoreTargets NAMESPACE cgaprt:: DESTINATION ${_cmake_dir})
install(EXPORT cgaprtRuntimeTargets NAMESPACE cgaprt:: DESTINATION ${_cmake_dir})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/cgaprtConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/cgaprtConfig.cmake INSTALL_DESTINATION ${_cmake_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/cgaprtConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/cgaprtConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/cgaprtConfigVersion.cmake
        DESTINATION ${_cmake_dir})
