# A downstream project: finds an installed cgaprt and links its namespaced targets, built as engines
# build (-Wall -Wextra -Wpedantic -Wshadow -Werror, C++14, the headers NOT treated as system headers).
cmake_minimum_required(VERSION 3.20)
project(cgaprt_consumer LANGUAGES CXX)
find_package(cgaprt CONFIG REQUIRED COMPONENTS runtime)
# every_kernel.cpp: header-only use of every generated header (kernels instantiated there);
# main.cpp: the compiled rotation paths and runtime, kernels linked (CGAPRT_EXTERN_KERNELS).
add_executable(cgaprt_consumer main.cpp every_kernel.cpp)
target_link_libraries(cgaprt_consumer PRIVATE cgaprt::runtime cgaprt::rotation cgaprt::kernels)
set_target_properties(cgaprt_consumer PROPERTIES CXX_STANDARD 14 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF
                                                 NO_SYSTEM_FROM_IMPORTED ON)
target_compile_options(cgaprt_consumer PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror)
