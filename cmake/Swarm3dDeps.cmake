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
  find_package(Freetype REQUIRED)
endif()
# Open MPI (Debian's libopenmpi-dev) spreads batch, tune and reproduce over the ranks of an MPI
# job; without it the program is one process, as before
if(SWARM3D_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
if(SWARM3D_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(SWARM3D_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
