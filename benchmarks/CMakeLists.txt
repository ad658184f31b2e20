# Benchmark programs: each prints a table (and writes CSV) of measurements taken in one run.
add_library(guardspeed_cdt_baseline STATIC cgal_cdt_baseline.cpp)
target_link_libraries(guardspeed_cdt_baseline PUBLIC guardspeed_core PRIVATE CGAL::CGAL)

add_executable(bench_scaling bench_scaling.cpp)
target_link_libraries(bench_scaling PRIVATE guardspeed_core guardspeed_cdt_baseline)
target_compile_definitions(bench_scaling PRIVATE GUARDSPEED_DATA_DIR="${GUARDSPEED_DATA_DIR}")
set_target_properties(bench_scaling PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/benchmarks)

add_executable(bench_solvers bench_solvers.cpp)
target_link_libraries(bench_solvers PRIVATE guardspeed_app)
target_compile_definitions(bench_solvers PRIVATE GUARDSPEED_DATA_DIR="${GUARDSPEED_DATA_DIR}")
set_target_properties(bench_solvers PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/benchmarks)

add_executable(bench_roadmaps bench_roadmaps.cpp)
target_link_libraries(bench_roadmaps PRIVATE guardspeed_app)
target_compile_definitions(bench_roadmaps PRIVATE GUARDSPEED_DATA_DIR="${GUARDSPEED_DATA_DIR}")
set_target_properties(bench_roadmaps PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/benchmarks)

add_executable(bench_study bench_study.cpp)
target_link_libraries(bench_study PRIVATE guardspeed_app)
target_compile_definitions(bench_study PRIVATE GUARDSPEED_DATA_DIR="${GUARDSPEED_DATA_DIR}")
set_target_properties(bench_study PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/benchmarks)
