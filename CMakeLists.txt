cmake_minimum_required(VERSION 3.25)
project(swarm3d VERSION 0.1.0 LANGUAGES C CXX)

# swarm3d: decentralized 3D mobile robotic sensor networks on Bullet, rendered with OSMesa.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SWARM3D_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SWARM3D_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SWARM3D_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(SWARM3D_BUILD_RENDER "Build the OSMesa renderer" ON)
option(SWARM3D_MPI "Spread batch/tune/reproduce over MPI ranks when MPI is found" ON)
option(SWARM3D_PYTHON "Build the swarm3d Python module when pybind11 and Python are found" ON)
option(SWARM3D_LIBFUZZER "Build the loader's libFuzzer target (clang; tests/fuzz)" OFF)

find_program(SWARM3D_CCACHE ccache)
if(SWARM3D_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${SWARM3D_CCACHE})
  set(CMAKE_C_COMPILER_LAUNCHER ${SWARM3D_CCACHE})
endif()

include(cmake/Swarm3dDeps.cmake)

add_library(swarm3d_options INTERFACE)
target_compile_options(swarm3d_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
# nothing reads errno after a math call: without it GCC inlines sqrt and merges the repeated
# sin/cos of one angle (the same results, bit for bit; a fifth of the crowded tick was sincos)
target_compile_options(swarm3d_options INTERFACE -fno-math-errno)
# position-independent code (for the Python module) without the interposition rule that would
# stop GCC inlining and cloning the libraries' own exported functions
target_compile_options(swarm3d_options INTERFACE -fno-semantic-interposition)
target_include_directories(swarm3d_options INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_definitions(swarm3d_options INTERFACE SWARM3D_VERSION="${PROJECT_VERSION}")
if(SWARM3D_SANITIZE)
  target_compile_options(swarm3d_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(swarm3d_options INTERFACE -fsanitize=address,undefined)
endif()
if(SWARM3D_LIBFUZZER)
  # coverage feedback for libFuzzer in every library the target links
  target_compile_options(swarm3d_options INTERFACE -fsanitize=fuzzer-no-link)
endif()

add_subdirectory(engine)
add_subdirectory(controllers)
if(SWARM3D_BUILD_RENDER)
  add_subdirectory(render)
endif()
add_subdirectory(scenarios)
if(pybind11_FOUND)
  add_subdirectory(python)
endif()

# `cmake --install`: the program, and find_package(swarm3d) with swarm3d_add_scenario_tests
include(GNUInstallDirs)
include(cmake/Swarm3dScenarioTests.cmake)
install(TARGETS swarm3d EXPORT swarm3dTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT swarm3dTargets NAMESPACE swarm3d:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/swarm3d)
install(FILES cmake/swarm3dConfig.cmake cmake/Swarm3dScenarioTests.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/swarm3d)

if(SWARM3D_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SWARM3D_BUILD_BENCH)
  add_subdirectory(bench)
endif()
