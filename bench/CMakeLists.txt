# Benchmarks (Google Benchmark or bench binaries that print a table); never run by ctest.

# bench_engine: stock and tuned Bullet vs a full World::Tick on 1 and 2 threads, memory, and a
# 10 000-vehicle rendezvous
add_executable(bench_engine bench_engine.cpp)
target_link_libraries(bench_engine PRIVATE swarm3d::scenarios swarm3d::engine swarm3d::bullet
  swarm3d_options)

# bench_render: ms per 1280x720 frame (draw, text overlay, PNG encoding apart) for 100..10 000 vehicles
if(SWARM3D_BUILD_RENDER)
  add_executable(bench_render bench_render.cpp)
  target_link_libraries(bench_render PRIVATE swarm3d::render benchmark::benchmark PNG::PNG
    swarm3d_options)
  target_compile_definitions(bench_render PRIVATE SWARM3D_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# bench_frames: wall and CPU time of the coverage demo with and without frames, and their ratio
if(SWARM3D_BUILD_RENDER)
  add_executable(bench_frames bench_frames.cpp)
  target_link_libraries(bench_frames PRIVATE swarm3d::scenarios swarm3d_options)
endif()

# bench_batch: trials per second of `swarm3d batch` on the coverage scenario, 1 and 2 jobs
add_executable(bench_batch bench_batch.cpp)
target_link_libraries(bench_batch PRIVATE swarm3d::scenarios swarm3d_options)

# bench_avoidance: World::Tick with collision avoidance on, off, and without proximity sensing
add_executable(bench_avoidance bench_avoidance.cpp)
target_link_libraries(bench_avoidance PRIVATE swarm3d::engine swarm3d::controllers_base swarm3d_options)
