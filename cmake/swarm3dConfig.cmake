# find_package(swarm3d): the swarm3d program (swarm3d::swarm3d) and swarm3d_add_scenario_tests.
include("${CMAKE_CURRENT_LIST_DIR}/swarm3dTargets.cmake")
include("${CMAKE_CURRENT_LIST_DIR}/Swarm3dScenarioTests.cmake")
