# Installs the build tree into a private prefix, then builds and runs the consumer project against
# it twice: through find_package(guardspeed), and through pkg-config with the compiler alone.
# -DBUILD=<guardspeed build dir> -DSOURCE=<this folder> -DWORK=<scratch dir> -DPLAN=<floor plan>
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/prefix
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
file(GLOB_RECURSE installed_headers ${WORK}/prefix/include/guardspeed/*.h)
foreach(h ${installed_headers})
  file(STRINGS ${h} quoted REGEX "#include \"")
  if(quoted)
    message(FATAL_ERROR "${h} includes by a quoted name (needs include/guardspeed on the path): ${quoted}")
  endif()
endforeach()
foreach(f include/guardspeed/guardspeed.h include/guardspeed/version.h include/guardspeed/report/write_geojson.h bin/guardspeed
          lib/cmake/guardspeed/guardspeedConfig.cmake lib/pkgconfig/guardspeed.pc)
  if(NOT EXISTS ${WORK}/prefix/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE} -B ${WORK}/build -DCMAKE_PREFIX_PATH=${WORK}/prefix
                        -DCMAKE_BUILD_TYPE=Release
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the consumer failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK}/build RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the consumer failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${WORK}/build/consumer ${PLAN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "find_package consumer: ${out}${err}")
if(NOT rc EQUAL 0 OR NOT out MATCHES "^guardspeed [0-9]+\\.[0-9]+\\.[0-9]+: [0-9]+ guards, V_g\\* = [0-9.e-]+, proved")
  message(FATAL_ERROR "the consumer did not solve the plan (${rc}): ${out}${err}")
endif()
# pkg-config, no CMake.
set(ENV{PKG_CONFIG_PATH} ${WORK}/prefix/lib/pkgconfig)
execute_process(COMMAND pkg-config --cflags --libs guardspeed RESULT_VARIABLE rc OUTPUT_VARIABLE flags
                OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "pkg-config does not know guardspeed")
endif()
separate_arguments(flags UNIX_COMMAND "${flags}")
# pkg-config's flags alone: its Libs carry the rpath, so the program runs without LD_LIBRARY_PATH.
execute_process(COMMAND c++ -std=c++17 ${SOURCE}/main.cpp -o ${WORK}/consumer_pc ${flags}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "compiling with pkg-config flags failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${WORK}/consumer_pc ${PLAN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "proved")
  message(FATAL_ERROR "the pkg-config consumer failed (${rc}): ${out}${err}")
endif()
