# swarm3d_add_scenario_tests: scenario files with an `expect:` block as CTest tests.
#
#   swarm3d_add_scenario_tests(
#     DIRECTORY dir...        folders searched for *.yaml / *.yml (recursively)
#     [FILES file...]         more scenario files
#     [PREFIX name]           test name prefix (default "scenario.")
#     [SWARM3D exe]           the swarm3d program (default: the swarm3d::swarm3d target)
#     [JOBS n]                runs at a time inside one test (default 1; also the test's PROCESSORS)
#     [TIMEOUT s]             per test (default 1500)
#     [LABELS label...]       CTest labels (default "scenario")
#     [ARGS arg...])          more `swarm3d check` arguments, e.g. --set vehicles.count=20
#
# Each file with a top-level `expect:` line becomes one test, `swarm3d check FILE --quiet`, named
# PREFIX + the file's stem. It fails when an expectation fails (exit 1) or the file does not load
# (exit 2), and its output names the failing figures and the command that reruns the trial.
function(swarm3d_add_scenario_tests)
  cmake_parse_arguments(ARG "" "PREFIX;SWARM3D;JOBS;TIMEOUT" "DIRECTORY;FILES;LABELS;ARGS" ${ARGN})
  if(NOT DEFINED ARG_PREFIX)
    set(ARG_PREFIX "scenario.")
  endif()
  if(NOT ARG_JOBS)
    set(ARG_JOBS 1)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 1500)
  endif()
  if(NOT ARG_LABELS)
    set(ARG_LABELS scenario)
  endif()
  if(NOT ARG_SWARM3D)
    if(TARGET swarm3d::swarm3d)
      set(ARG_SWARM3D "$<TARGET_FILE:swarm3d::swarm3d>")
    else()
      find_program(SWARM3D_PROGRAM swarm3d REQUIRED)
      set(ARG_SWARM3D "${SWARM3D_PROGRAM}")
    endif()
  endif()

  set(files ${ARG_FILES})
  foreach(dir IN LISTS ARG_DIRECTORY)
    get_filename_component(dir "${dir}" ABSOLUTE)
    if(NOT IS_DIRECTORY "${dir}")
      message(FATAL_ERROR "swarm3d_add_scenario_tests: ${dir} is not a folder")
    endif()
    file(GLOB_RECURSE found LIST_DIRECTORIES false "${dir}/*.yaml" "${dir}/*.yml")
    list(SORT found)
    list(APPEND files ${found})
    # a new or removed scenario file re-runs the configure step
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${dir}")
  endforeach()

  foreach(file IN LISTS files)
    get_filename_component(file "${file}" ABSOLUTE)
    file(STRINGS "${file}" expect_lines REGEX "^expect:")
    if(NOT expect_lines)
      continue()
    endif()
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${file}")
    get_filename_component(stem "${file}" NAME_WE)
    add_test(NAME "${ARG_PREFIX}${stem}"
      COMMAND "${ARG_SWARM3D}" check "${file}" --quiet --jobs ${ARG_JOBS} ${ARG_ARGS})
    set_tests_properties("${ARG_PREFIX}${stem}" PROPERTIES
      LABELS "${ARG_LABELS}" PROCESSORS ${ARG_JOBS} TIMEOUT ${ARG_TIMEOUT})
  endforeach()
endfunction()
