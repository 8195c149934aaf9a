# swarm3d_scenarios: the YAML loader (the only yaml-cpp user), the runner and outputs;
# swarm3d: the command-line program.
add_library(swarm3d_scenarios STATIC
  cli.cpp
  output.cpp
  output_dir.cpp
  interrupt.cpp
  loader.cpp
  load_world.cpp
  validate.cpp
  yaml_section.cpp
  expect_schema.cpp
  expect.cpp
  work_pool.cpp
  check.cpp
  plot.cpp
  cmd_check.cpp
  runner.cpp
  run_folder.cpp
  cmd_run.cpp
  cmd_grids.cpp
  stats.cpp
  batch.cpp
  batch_resume.cpp
  cmd_batch.cpp
  tune.cpp
  cmd_tune.cpp
  reproduce.cpp
  reproduce_cases.cpp
  reproduce_levy_cases.cpp
  reproduce_text.cpp
  trial_codec.cpp
  trial_farm.cpp
  ranks.cpp
)
target_link_libraries(swarm3d_scenarios PUBLIC swarm3d::engine swarm3d::controllers
  Threads::Threads PRIVATE yaml-cpp NLopt::nlopt)
# reproduce and the batch bench find the thesis scenarios here unless told otherwise
target_compile_definitions(swarm3d_scenarios PUBLIC
  SWARM3D_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
if(TARGET swarm3d_render)
  target_link_libraries(swarm3d_scenarios PUBLIC swarm3d_render)
  target_compile_definitions(swarm3d_scenarios PUBLIC SWARM3D_HAVE_RENDER)
endif()
if(MPI_CXX_FOUND)
  target_link_libraries(swarm3d_scenarios PRIVATE MPI::MPI_CXX)
  set_source_files_properties(ranks.cpp PROPERTIES COMPILE_DEFINITIONS SWARM3D_HAVE_MPI
                                                   SKIP_UNITY_BUILD_INCLUSION ON)
endif()
add_library(swarm3d::scenarios ALIAS swarm3d_scenarios)

add_executable(swarm3d main.cpp)
target_link_libraries(swarm3d PRIVATE swarm3d::scenarios)
add_executable(swarm3d::swarm3d ALIAS swarm3d)
