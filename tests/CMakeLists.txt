# One GoogleTest executable per source file, discovered by ctest.
function(swarm3d_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  # The test files themselves at -O0 and without the sanitizers' instrumentation: the sanitizers
  # watch the libraries under test (and every heap block, through their allocator), while
  # instrumenting and optimizing gtest's macro expansions was half of the CI build.
  foreach(source IN LISTS ARG_SOURCES)
    if(NOT IS_ABSOLUTE "${source}")
      set_source_files_properties(${source} PROPERTIES COMPILE_OPTIONS "-O0;-fno-sanitize=all")
    endif()
  endforeach()
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main swarm3d_options)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "SWARM3D_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

swarm3d_add_test(lattice_test SOURCES controllers/lattice_test.cpp LIBS swarm3d::lattice)

# controllers: guidance, consensus, rendezvous, registry
swarm3d_add_test(guidance_test
  SOURCES controllers/guidance_test.cpp ${PROJECT_SOURCE_DIR}/engine/vehicle_profile.cpp
  LIBS swarm3d::controllers_base)
swarm3d_add_test(orca_test SOURCES controllers/orca_test.cpp LIBS swarm3d::controllers_base)
swarm3d_add_test(avoidance_test
  SOURCES controllers/avoidance_test.cpp ${PROJECT_SOURCE_DIR}/engine/vehicle_profile.cpp
  LIBS swarm3d::controllers_base)
swarm3d_add_test(stations_test SOURCES controllers/stations_test.cpp LIBS swarm3d::controllers_base)
swarm3d_add_test(avoidance_encounter_test SOURCES controllers/avoidance_encounter_test.cpp
  LIBS swarm3d::controllers_base swarm3d::engine)
swarm3d_add_test(consensus_test SOURCES controllers/consensus_test.cpp LIBS swarm3d::controllers_base)
swarm3d_add_test(rendezvous_test SOURCES controllers/rendezvous_test.cpp LIBS swarm3d::controllers_base)
swarm3d_add_test(registry_test SOURCES controllers/registry_test.cpp LIBS swarm3d::controllers)

# controllers: grid search and Lévy search (ch. 3-5)
swarm3d_add_test(grid_search_test SOURCES controllers/grid_search_test.cpp LIBS swarm3d::search)
swarm3d_add_test(levy_search_test SOURCES controllers/levy_search_test.cpp LIBS swarm3d::search)

# controllers: formation building (ch. 6)
swarm3d_add_test(formation_config_test SOURCES controllers/formation_config_test.cpp LIBS swarm3d::formation)
swarm3d_add_test(formation_test SOURCES controllers/formation_test.cpp LIBS swarm3d::formation)

# scenarios: command-line helpers, outputs, loader, runner, `swarm3d run`
swarm3d_add_test(cli_test SOURCES scenarios/cli_test.cpp LIBS swarm3d::scenarios)
swarm3d_add_test(output_test SOURCES scenarios/output_test.cpp LIBS swarm3d::scenarios)
swarm3d_add_test(loader_test SOURCES scenarios/loader_test.cpp LIBS swarm3d::scenarios)
swarm3d_add_test(validate_test SOURCES scenarios/validate_test.cpp LIBS swarm3d::scenarios)
swarm3d_add_test(batch_resume_test SOURCES scenarios/batch_resume_test.cpp LIBS swarm3d::scenarios)
target_compile_definitions(batch_resume_test PRIVATE SWARM3D_BINARY="$<TARGET_FILE:swarm3d>")
add_dependencies(batch_resume_test swarm3d)

# engine: one executable per engine source file
swarm3d_add_test(engine_region_test SOURCES engine/region_test.cpp LIBS swarm3d::engine)
swarm3d_add_test(engine_clock_test SOURCES engine/clock_test.cpp LIBS swarm3d::engine)
swarm3d_add_test(engine_comm_graph_test SOURCES engine/comm_graph_test.cpp LIBS swarm3d::engine)
swarm3d_add_test(engine_proximity_sensor_test SOURCES engine/proximity_sensor_test.cpp LIBS swarm3d::engine)
swarm3d_add_test(engine_vehicle_test SOURCES engine/vehicle_test.cpp LIBS swarm3d::engine)
swarm3d_add_test(engine_targets_test SOURCES engine/targets_test.cpp LIBS swarm3d::engine)
swarm3d_add_test(engine_target_sensor_test SOURCES engine/target_sensor_test.cpp LIBS swarm3d::engine)
swarm3d_add_test(engine_world_test SOURCES engine/world_test.cpp LIBS swarm3d::engine)
swarm3d_add_test(engine_world_alloc_test SOURCES engine/world_alloc_test.cpp LIBS swarm3d::engine)
swarm3d_add_test(engine_worker_pool_test SOURCES engine/worker_pool_test.cpp LIBS swarm3d::engine)
swarm3d_add_test(engine_bullet_abi_test SOURCES engine/bullet_abi_test.cpp LIBS swarm3d::bullet)
swarm3d_add_test(engine_physics_test SOURCES engine/physics_test.cpp
  LIBS swarm3d::engine swarm3d::bullet)
swarm3d_add_test(coverage_test SOURCES controllers/coverage_test.cpp
  LIBS swarm3d::coverage swarm3d::scenarios)
swarm3d_add_test(spread_rules_test SOURCES controllers/spread_rules_test.cpp LIBS swarm3d::coverage)
swarm3d_add_test(formation_scenarios_test SOURCES scenarios/formation_scenarios_test.cpp LIBS swarm3d::scenarios)
swarm3d_add_test(search_scenarios_test SOURCES scenarios/search_scenarios_test.cpp LIBS swarm3d::scenarios)
swarm3d_add_test(runner_test SOURCES scenarios/runner_test.cpp LIBS swarm3d::scenarios)
swarm3d_add_test(scenario_run_test SOURCES scenarios/scenario_run_test.cpp LIBS swarm3d::scenarios)
swarm3d_add_test(cmd_run_test SOURCES scenarios/cmd_run_test.cpp LIBS swarm3d::scenarios)
target_compile_definitions(cmd_run_test PRIVATE SWARM3D_BINARY="$<TARGET_FILE:swarm3d>")
add_dependencies(cmd_run_test swarm3d)

# `expect:` blocks and `swarm3d check`
swarm3d_add_test(expect_test SOURCES scenarios/expect_test.cpp LIBS swarm3d::scenarios)
swarm3d_add_test(check_test SOURCES scenarios/check_test.cpp LIBS swarm3d::scenarios)
target_compile_definitions(check_test PRIVATE SWARM3D_BINARY="$<TARGET_FILE:swarm3d>")
add_dependencies(check_test swarm3d)
swarm3d_add_test(plot_test SOURCES scenarios/plot_test.cpp LIBS swarm3d::scenarios)
# the CMake helper users call, on fixtures: one passes, one must fail
swarm3d_add_scenario_tests(FILES data/check/rendezvous_meets.yaml PREFIX "check_helper.")
swarm3d_add_scenario_tests(FILES data/check/rendezvous_too_strict.yaml PREFIX "check_helper.")
set_tests_properties(check_helper.rendezvous_too_strict PROPERTIES
  PASS_REGULAR_EXPRESSION "FAIL  [^ ]*rendezvous_too_strict.yaml  rounds = [0-9]+ \\(max 1\\)")
# the README's recipe: install, find_package(swarm3d) in another project, its ctest
add_test(NAME check_helper.installed_in_another_project
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/external_project
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/external_project.cmake)
# every shipped scenario held to its expectations, with the JUnit report CI systems read.
# SWARM3D_CHECK_BUILD_DIR names an optimized build whose swarm3d does it (scripts/test passes the
# demo's build/release): under the sanitizers the four coverage runs took 530 s of a 924 s CI
# run, against 100 s optimized. The sanitizers still run every algorithm through the unit tests
# and two rounds of every shipped scenario (Runner.EveryShippedScenario*). A setup test brings that
# binary up to date first, so it never checks stale code.
set(SWARM3D_CHECK_BUILD_DIR "" CACHE PATH
    "an optimized swarm3d build folder whose binary checks scenarios/ (empty: this build's)")
if(SWARM3D_CHECK_BUILD_DIR)
  add_test(NAME swarm3d_check_binary
    COMMAND ${CMAKE_COMMAND} --build ${SWARM3D_CHECK_BUILD_DIR} --target swarm3d)
  set_tests_properties(swarm3d_check_binary PROPERTIES FIXTURES_SETUP check_binary
    PROCESSORS 2 TIMEOUT 1500)
  set(check_binary ${SWARM3D_CHECK_BUILD_DIR}/scenarios/swarm3d)
else()
  set(check_binary $<TARGET_FILE:swarm3d>)
endif()
add_test(NAME swarm3d_check_scenarios
  COMMAND ${check_binary} check ${PROJECT_SOURCE_DIR}/scenarios --quiet --jobs 2
          --junit ${CMAKE_CURRENT_BINARY_DIR}/junit/scenarios.xml)
set_tests_properties(swarm3d_check_scenarios PROPERTIES PROCESSORS 2 TIMEOUT 1500 LABELS scenario
  COST 1000)
if(SWARM3D_CHECK_BUILD_DIR)
  set_tests_properties(swarm3d_check_scenarios PROPERTIES FIXTURES_REQUIRED check_binary)
endif()

# render/: the OSMesa renderer (headless; llvmpipe)
if(SWARM3D_BUILD_RENDER)
  swarm3d_add_test(render_camera_test SOURCES render/camera_test.cpp LIBS swarm3d::render)
  swarm3d_add_test(render_contact_sheet_test SOURCES render/contact_sheet_test.cpp LIBS swarm3d::render)
  swarm3d_add_test(render_frame_recorder_test SOURCES render/frame_recorder_test.cpp LIBS swarm3d::render)
  swarm3d_add_test(render_half_res_layer_test SOURCES render/half_res_layer_test.cpp
    LIBS swarm3d::render)
  swarm3d_add_test(render_link_selection_test SOURCES render/link_selection_test.cpp
    LIBS swarm3d::render)
  swarm3d_add_test(render_mesh_test SOURCES render/mesh_test.cpp LIBS swarm3d::render)
  swarm3d_add_test(render_osmesa_context_test SOURCES render/osmesa_context_test.cpp LIBS swarm3d::render)
  swarm3d_add_test(render_overlay_test SOURCES render/overlay_test.cpp LIBS swarm3d::render)
  swarm3d_add_test(render_png_writer_test SOURCES render/png_writer_test.cpp LIBS swarm3d::render)
  swarm3d_add_test(render_scene_renderer_test SOURCES render/scene_renderer_test.cpp LIBS swarm3d::render)
  swarm3d_add_test(render_video_test SOURCES render/video_test.cpp LIBS swarm3d::render)
  swarm3d_add_test(frames_test SOURCES scenarios/frames_test.cpp
    LIBS swarm3d::scenarios swarm3d::render)
endif()

# batch, tune and their statistics
swarm3d_add_test(scenarios_stats_test SOURCES scenarios/stats_test.cpp LIBS swarm3d::scenarios)
swarm3d_add_test(scenarios_reproduce_cases_test SOURCES scenarios/reproduce_cases_test.cpp
  LIBS swarm3d::scenarios)
swarm3d_add_test(scenarios_batch_test SOURCES scenarios/batch_test.cpp LIBS swarm3d::scenarios)
swarm3d_add_test(scenarios_tune_test SOURCES scenarios/tune_test.cpp LIBS swarm3d::scenarios)
swarm3d_add_test(shape_formation_test SOURCES controllers/shape_formation_test.cpp LIBS swarm3d::coverage)

# MPI: batch and tune under `mpirun -np 2` write byte-identical folders to one process's
swarm3d_add_test(trial_codec_test SOURCES scenarios/trial_codec_test.cpp LIBS swarm3d::scenarios)
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
  set(mpi_cases
    "batch|${PROJECT_SOURCE_DIR}/scenarios/rendezvous.yaml|--trials|8"
    "tune|${PROJECT_SOURCE_DIR}/scenarios/rendezvous.yaml|--param|comms.range=20:60:3|--objective|rounds|--trials|3")
  foreach(args IN LISTS mpi_cases)
    string(REGEX MATCH "^[a-z]+" command "${args}")
    add_test(NAME mpi.${command}_matches_one_process
      COMMAND ${CMAKE_COMMAND} -DSWARM3D=$<TARGET_FILE:swarm3d> -DMPIEXEC=${MPIEXEC_EXECUTABLE}
              -DWORK=${CMAKE_CURRENT_BINARY_DIR}/mpi_${command} -DARGS=${args}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi/compare_ranks.cmake)
    # Open MPI's own allocations outlive MPI_Finalize: LeakSanitizer would report them as ours
    set_tests_properties(mpi.${command}_matches_one_process PROPERTIES PROCESSORS 2 TIMEOUT 600
      LABELS mpi ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  endforeach()
else()
  add_test(NAME mpi.skipped COMMAND sh -c "echo 'MPI is not built (libopenmpi-dev not found): the MPI tests are skipped'; exit 77")
  set_tests_properties(mpi.skipped PROPERTIES SKIP_RETURN_CODE 77 LABELS mpi)
endif()

# fuzzing the loader and --set (tests/fuzz): a mutation driver under the sanitizers, run for
# 30 s by every `scripts/test`; with clang, -DSWARM3D_LIBFUZZER=ON also builds a libFuzzer target
add_library(swarm3d_fuzz_target STATIC fuzz/fuzz_target.cpp fuzz/mutator.cpp)
target_link_libraries(swarm3d_fuzz_target PUBLIC swarm3d::scenarios swarm3d_options)
add_executable(swarm3d_fuzz fuzz/fuzz_main.cpp)
target_link_libraries(swarm3d_fuzz PRIVATE swarm3d_fuzz_target Threads::Threads)
add_test(NAME fuzz_loader
  COMMAND swarm3d_fuzz --seconds 30 --seed 1 --crash-dir ${CMAKE_CURRENT_BINARY_DIR}
          ${PROJECT_SOURCE_DIR}/scenarios ${CMAKE_CURRENT_SOURCE_DIR}/data/check)
set_tests_properties(fuzz_loader PROPERTIES TIMEOUT 120 LABELS fuzz
  PASS_REGULAR_EXPRESSION "0 crashes, 0 hangs")
if(SWARM3D_LIBFUZZER)
  add_executable(swarm3d_libfuzzer fuzz/fuzz_target.cpp)
  target_link_libraries(swarm3d_libfuzzer PRIVATE swarm3d::scenarios swarm3d_options)
  target_link_options(swarm3d_libfuzzer PRIVATE -fsanitize=fuzzer)
endif()

# the Python module (python/): its unittest files, and the examples, with Debian's interpreter
if(TARGET swarm3d_python)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import numpy" RESULT_VARIABLE SWARM3D_NO_NUMPY
                  OUTPUT_QUIET ERROR_QUIET)
endif()
if(TARGET swarm3d_python AND SWARM3D_NO_NUMPY EQUAL 0)
  set(SWARM3D_PYTHON_ENV
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python:${CMAKE_CURRENT_SOURCE_DIR}/python:${PROJECT_SOURCE_DIR}/examples/python"
    "SWARM3D_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "SWARM3D_BIN=$<TARGET_FILE:swarm3d>"
    "PYTHONDONTWRITEBYTECODE=1")
  if(SWARM3D_SANITIZE)
    # the module is instrumented: the ASan runtime must be the first library Python loads, with
    # libstdc++ beside it (ASan's __cxa_throw interceptor looks for it at start-up); the
    # interpreter's own allocations that live to exit are not our leaks
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                    OUTPUT_VARIABLE SWARM3D_LIBASAN OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
                    OUTPUT_VARIABLE SWARM3D_LIBSTDCXX OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND SWARM3D_PYTHON_ENV "LD_PRELOAD=${SWARM3D_LIBASAN}:${SWARM3D_LIBSTDCXX}"
      "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
  foreach(name load run world)
    add_test(NAME python.${name}
      COMMAND ${Python_EXECUTABLE} -m unittest -v test_${name})
    set_tests_properties(python.${name} PROPERTIES ENVIRONMENT "${SWARM3D_PYTHON_ENV}"
      LABELS python TIMEOUT 600)
  endforeach()
  # the examples run as a user runs them (quick settings; matplotlib and SciPy when installed)
  foreach(example run_and_plot coverage_agent tune_formation rendezvous_agent)
    add_test(NAME python.example_${example}
      COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/${example}.py --quick
              --out ${CMAKE_CURRENT_BINARY_DIR}/python_${example})
    set_tests_properties(python.example_${example} PROPERTIES ENVIRONMENT "${SWARM3D_PYTHON_ENV}"
      LABELS python TIMEOUT 600 SKIP_RETURN_CODE 77)
  endforeach()
else()
  add_test(NAME python.skipped COMMAND sh -c "echo 'the Python module is not built (pybind11-dev, python3-dev or python3-numpy missing): its tests are skipped'; exit 77")
  set_tests_properties(python.skipped PROPERTIES SKIP_RETURN_CODE 77 LABELS python)
endif()
