# Runs ${GS} ${ARGS} --json twice; passes when both runs exit alike and write the same report,
# timings aside.
string(REPLACE "|" ";" args "${ARGS}")
foreach(k 1 2)
  execute_process(COMMAND ${GS} ${args} --json ${OUT}.${k}.json RESULT_VARIABLE rc${k} OUTPUT_QUIET ERROR_QUIET
                  TIMEOUT 300)
  file(READ ${OUT}.${k}.json json${k})
  string(REGEX REPLACE "\"timings_ms\": {[^}]*}" "" json${k} "${json${k}}")
endforeach()
if(NOT rc1 EQUAL rc2)
  message(FATAL_ERROR "exit codes differ: ${rc1} and ${rc2}")
endif()
if(json1 STREQUAL "")
  message(FATAL_ERROR "no report written")
endif()
if(NOT json1 STREQUAL json2)
  message(FATAL_ERROR "the two runs wrote different reports (${OUT}.1.json, ${OUT}.2.json)")
endif()
