# Controllers link no Bullet: they see only engine/ value types (swarm3d::core).
# One small library per algorithm family, so each builds and tests on its own;
# swarm3d_controllers (the registry) links them all.

# swarm3d_lattice: the four space-filling grids of ch. 2 (nearest vertex, neighbours, vertex sets).
add_library(swarm3d_lattice STATIC lattice.cpp)
target_link_libraries(swarm3d_lattice PUBLIC swarm3d::core)
add_library(swarm3d::lattice ALIAS swarm3d_lattice)

# swarm3d_controllers_base: guidance with collision avoidance (ORCA), stations, consensus and the
# rendezvous algorithm.
add_library(swarm3d_controllers_base STATIC
  orca.cpp avoidance.cpp guidance.cpp stations.cpp consensus.cpp rendezvous.cpp)
target_link_libraries(swarm3d_controllers_base PUBLIC swarm3d::core)
add_library(swarm3d::controllers_base ALIAS swarm3d_controllers_base)

# swarm3d_grid_checks: what the grid algorithms refuse at load (spacing below the safety distance,
# too many vertices), shared by search and coverage.
add_library(swarm3d_grid_checks STATIC grid_checks.cpp)
target_link_libraries(swarm3d_grid_checks PUBLIC swarm3d::lattice swarm3d::controllers_base)
add_library(swarm3d::grid_checks ALIAS swarm3d_grid_checks)

# swarm3d_search: grid random search (ch. 3) and grid-based Lévy flight with its baselines (ch. 4-5).
add_library(swarm3d_search STATIC grid_search.cpp levy_search.cpp search_map.cpp)
target_link_libraries(swarm3d_search PUBLIC swarm3d::grid_checks)
add_library(swarm3d::search ALIAS swarm3d_search)

# swarm3d_formation: 3D formation building, named and anonymous (ch. 6).
add_library(swarm3d_formation STATIC formation_config.cpp formation.cpp)
target_link_libraries(swarm3d_formation PUBLIC swarm3d::core swarm3d::controllers_base)
add_library(swarm3d::formation ALIAS swarm3d_formation)

# swarm3d_controllers: the registry of every algorithm; link each family's library here.
add_library(swarm3d_controllers STATIC registry.cpp)
target_link_libraries(swarm3d_controllers PUBLIC
  swarm3d::controllers_base
  swarm3d::formation
  swarm3d::search
  swarm3d::coverage
)
add_library(swarm3d::controllers ALIAS swarm3d_controllers)

# swarm3d_coverage: complete sensing coverage and shapes on the four grids (ch. 2).
add_library(swarm3d_coverage STATIC coverage.cpp spread_agent.cpp spread_rivals.cpp
  shape_formation.cpp)
target_link_libraries(swarm3d_coverage PUBLIC swarm3d::grid_checks)
add_library(swarm3d::coverage ALIAS swarm3d_coverage)
if(SWARM3D_SANITIZE)
  # collision avoidance is most of a crowded tick: optimized in the sanitizer build too (still
  # instrumented), which shortens the scenario check that CI runs under the sanitizers
  target_compile_options(swarm3d_controllers_base PRIVATE -O2)
endif()
