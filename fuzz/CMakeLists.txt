# libFuzzer targets (clang only): configure a separate build with
#   CXX=clang++ cmake -S . -B build-fuzz -DGUARDSPEED_BUILD_FUZZ=ON
# and run them with fuzz/run.sh build-fuzz SECONDS. Every library is instrumented (coverage,
# AddressSanitizer, UndefinedBehaviorSanitizer) by the options the top level sets.
foreach(target pol poly wkt geojson csv graphml graphml_xz pipeline cover outlines)
  add_executable(fuzz_${target} libfuzzer_main.cpp fuzz_targets.cpp)
  target_compile_definitions(fuzz_${target} PRIVATE GUARDSPEED_FUZZ_TARGET="${target}")
  target_link_libraries(fuzz_${target} PRIVATE guardspeed_app)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endforeach()
