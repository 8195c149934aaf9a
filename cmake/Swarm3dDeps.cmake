# Finds the Debian packages swarm3d builds against and wraps those without targets.

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)

# Debian's BulletConfig.cmake is broken; use CMake's FindBullet and wrap it once.
# Debian's Bullet is single precision: never define BT_USE_DOUBLE_PRECISION against it.
find_package(Bullet REQUIRED MODULE)
add_library(swarm3d_bullet INTERFACE)
target_include_directories(swarm3d_bullet SYSTEM INTERFACE ${BULLET_INCLUDE_DIRS})
target_link_libraries(swarm3d_bullet INTERFACE ${BULLET_LIBRARIES})
add_library(swarm3d::bullet ALIAS swarm3d_bullet)

find_package(yaml-cpp REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
# NLopt's derivative-free optimizers drive `swarm3d tune` (its C API; the C++ one adds nothing here)
find_package(NLopt REQUIRED CONFIG)

if(SWARM3D_BUILD_RENDER)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  # libdeflate compresses the frames' PNGs several times faster than zlib for the same size
  # (bench_render's BM_EncodePng); libpng still reads them
  pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
  find_package(Freetype REQUIRED)
endif()
# Open MPI (Debian's libopenmpi-dev) spreads batch, tune and reproduce over the ranks of an MPI
# job; without it the program is one process, as before
if(SWARM3D_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
# pybind11 and NumPy (Debian's pybind11-dev, python3-numpy) build the `swarm3d` Python module
# (python/); without them there is no module and everything else builds as before
if(SWARM3D_PYTHON)
  # Debian's python3-numpy serves Debian's interpreter: a python3 found first on PATH (pyenv,
  # conda) would build a module for an interpreter that has no NumPy
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
  if(Python_FOUND)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 2.10 CONFIG QUIET)
  endif()
  if(pybind11_FOUND)
    # the static libraries go into the module's shared object, so they are built
    # position-independent (the program too: Debian's GCC makes PIE executables anyway)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  else()
    message(STATUS "swarm3d: no pybind11 (Debian pybind11-dev) for ${Python_EXECUTABLE}: "
                   "no Python module")
  endif()
endif()
if(SWARM3D_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(SWARM3D_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
