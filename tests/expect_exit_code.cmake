# Runs ${GS} ${ARGS}; passes when it exits ${CODE} and stdout + stderr match ${REGEX}.
string(REPLACE "|" ";" args "${ARGS}")
execute_process(COMMAND ${GS} ${args} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                TIMEOUT 300)
if(NOT rc EQUAL ${CODE})
  message(FATAL_ERROR "expected exit code ${CODE}, got '${rc}'; stdout: ${out}\nstderr: ${err}")
endif()
if(NOT "${out}${err}" MATCHES "${REGEX}")
  message(FATAL_ERROR "output does not match '${REGEX}':\n${out}${err}")
endif()
