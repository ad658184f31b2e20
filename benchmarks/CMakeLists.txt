# Benchmark programs: each prints a table (and writes CSV) of measurements taken in one run.
add_library(guardspeed_cdt_baseline STATIC cgal_cdt_baseline.cpp)
target_link_libraries(guardspeed_cdt_baseline PUBLIC guardspeed_core PRIVATE CGAL::CGAL)

# guardspeed_benchmark(NAME LIBRARY...): NAME.cpp, built into build/benchmarks, reading the shared
# polygons from GUARDSPEED_DATA_DIR.
function(guardspeed_benchmark name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_definitions(${name} PRIVATE GUARDSPEED_DATA_DIR="${GUARDSPEED_DATA_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/benchmarks)
endfunction()

guardspeed_benchmark(bench_scaling guardspeed_app guardspeed_cdt_baseline)
guardspeed_benchmark(bench_solvers guardspeed_app)
guardspeed_benchmark(bench_roadmaps guardspeed_app)
guardspeed_benchmark(bench_study guardspeed_app)
guardspeed_benchmark(bench_cover guardspeed_app)
