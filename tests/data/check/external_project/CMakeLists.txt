# A user's project that runs its scenario files as CTest tests through the installed swarm3d
# (what README's "Scenario files as tests" shows); driven by tests/cmake/external_project.cmake.
cmake_minimum_required(VERSION 3.25)
project(uses_swarm3d NONE)
find_package(swarm3d REQUIRED)
enable_testing()
swarm3d_add_scenario_tests(DIRECTORY scenarios PREFIX "mine.")
