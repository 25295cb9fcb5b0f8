# A bad input on 2 MPI ranks: every rank exits with code 2 and the error is printed once (by rank 0).
#   cmake -DPOPLAR=<poplar> -DMPIEXEC=<mpiexec> -DARGS="<arguments>" -P bad_input.cmake
# Each rank runs under sh, which prints the rank's own exit code.

separate_arguments(args UNIX_COMMAND "${ARGS}")
execute_process(COMMAND ${MPIEXEC} --oversubscribe --allow-run-as-root -np 2
                        sh -c "\"$@\"; echo \"exit code $?\"" sh ${POPLAR} -q ${args}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCHALL "exit code [0-9]+" codes "${out}")
if(NOT rc EQUAL 0 OR NOT codes STREQUAL "exit code 2;exit code 2")
    message(FATAL_ERROR "expected both ranks to exit with code 2, got: ${codes} (mpiexec: ${rc})\n${out}\n${err}")
endif()
string(REGEX MATCHALL "error:" errors "${err}")
list(LENGTH errors printed)
if(NOT printed EQUAL 1 OR NOT err MATCHES "^poplar: error: ")
    message(FATAL_ERROR "expected one error message, from rank 0; stderr:\n${err}")
endif()
message(STATUS "both ranks exited with code 2; stderr: ${err}")
