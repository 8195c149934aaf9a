# An MPI job against one process: runs `swarm3d ARGS --jobs 1 --out one/` and
# `mpirun -np 2 swarm3d ARGS --jobs 1 --out ranks/`, then requires the two output folders (and
# what each printed on stdout) to be byte-identical. Then a bad --set under mpirun: exit 2 and one
# error line, from rank 0 only.
#   cmake -DSWARM3D=... -DMPIEXEC=... -DWORK=... -DARGS="batch|file.yaml|--trials|8" -P compare_ranks.cmake
cmake_minimum_required(VERSION 3.20)

string(REPLACE "|" ";" ARGS "${ARGS}")
set(launcher ${MPIEXEC} -np 2 --oversubscribe)
execute_process(COMMAND id -u OUTPUT_VARIABLE uid OUTPUT_STRIP_TRAILING_WHITESPACE)
if(uid STREQUAL "0")
  list(APPEND launcher --allow-run-as-root)  # CI runs as root; Open MPI refuses it unless told
endif()
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

execute_process(COMMAND ${SWARM3D} ${ARGS} --jobs 1 --quiet --out ${WORK}/one
  RESULT_VARIABLE one_status OUTPUT_FILE ${WORK}/one.txt ERROR_VARIABLE one_err)
if(NOT one_status EQUAL 0)
  message(FATAL_ERROR "one process failed (${one_status}): ${one_err}")
endif()
execute_process(COMMAND ${launcher} ${SWARM3D} ${ARGS} --jobs 1 --quiet --out ${WORK}/ranks
  RESULT_VARIABLE ranks_status OUTPUT_FILE ${WORK}/ranks.txt ERROR_VARIABLE ranks_err)
if(NOT ranks_status EQUAL 0)
  message(FATAL_ERROR "mpirun -np 2 failed (${ranks_status}): ${ranks_err}")
endif()

file(GLOB_RECURSE files RELATIVE ${WORK}/one ${WORK}/one/*)
list(LENGTH files count)
if(count EQUAL 0)
  message(FATAL_ERROR "one process wrote nothing in ${WORK}/one")
endif()
foreach(f IN LISTS files)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/one/${f} ${WORK}/ranks/${f}
    RESULT_VARIABLE differ)
  if(NOT differ EQUAL 0)
    message(FATAL_ERROR "${f} differs between one process and mpirun -np 2 (${WORK})")
  endif()
endforeach()
file(GLOB_RECURSE ranks_files RELATIVE ${WORK}/ranks ${WORK}/ranks/*)
if(NOT files STREQUAL ranks_files)
  message(FATAL_ERROR "the folders hold different files: ${files} vs ${ranks_files}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/one.txt ${WORK}/ranks.txt
  RESULT_VARIABLE differ)
if(NOT differ EQUAL 0)
  message(FATAL_ERROR "stdout differs between one process and mpirun -np 2 (${WORK})")
endif()

# bad input: refused by rank 0 before any work, exit 2, one line naming the key
execute_process(COMMAND ${launcher} ${SWARM3D} ${ARGS} --set comms.range=-3 --out ${WORK}/bad
  RESULT_VARIABLE bad_status OUTPUT_VARIABLE bad_out ERROR_VARIABLE bad_err)
string(REGEX MATCHALL "comms.range: must be > 0" lines "${bad_err}")
list(LENGTH lines error_lines)
if(bad_status EQUAL 0 OR NOT error_lines EQUAL 1 OR EXISTS ${WORK}/bad)
  message(FATAL_ERROR "a bad --set under mpirun: status ${bad_status}, ${error_lines} error lines, "
                      "folder written: ${bad_err}")
endif()
message(STATUS "mpirun -np 2 matches one process: ${count} files; ${files}")
