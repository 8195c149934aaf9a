# swarm3d_core: header-only value types and seeded streams (no Bullet) that every layer uses.
add_library(swarm3d_core INTERFACE)
target_link_libraries(swarm3d_core INTERFACE swarm3d_options)
add_library(swarm3d::core ALIAS swarm3d_core)

# swarm3d_engine: the World on Bullet. Only physics, world.cpp and vehicle.cpp include Bullet.
add_library(swarm3d_engine STATIC
  comm_graph.cpp
  physics.cpp
  proximity_sensor.cpp
  region.cpp
  target_sensor.cpp
  targets.cpp
  vehicle.cpp
  vehicle_profile.cpp
  world.cpp
  worker_pool.cpp
)
target_link_libraries(swarm3d_engine PUBLIC swarm3d_core Threads::Threads PRIVATE swarm3d::bullet)
add_library(swarm3d::engine ALIAS swarm3d_engine)
if(SWARM3D_SANITIZE)
  # proximity sensing and the comm graph are the rest of a crowded tick: optimized (still
  # instrumented) in the sanitizer build, as controllers_base is
  target_compile_options(swarm3d_engine PRIVATE -O2)
endif()
