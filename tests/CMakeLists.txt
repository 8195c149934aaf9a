# One GoogleTest executable per source file, discovered by ctest.
function(swarm3d_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main swarm3d_options)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "SWARM3D_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()
