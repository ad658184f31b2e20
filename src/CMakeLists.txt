# Geometry core, I/O, planning and reports. CGAL appears only in triangulate.cpp and
# star_region.cpp; everything else uses the plain data of types.h.
add_library(guardspeed_core
  exact_geometry.cpp
  generate_polygon.cpp
  group_quadrilaterals.cpp
  io/parse_number.cpp
  io/read_csv.cpp
  io/read_geojson.cpp
  io/read_graphml.cpp
  io/read_pol.cpp
  io/read_polygon.cpp
  io/read_wkt.cpp
  partition.cpp
  plan_guards.cpp
  quadrilateralize.cpp
  star_region.cpp
  triangulate.cpp
  validate_polygon.cpp
)
add_library(guardspeed::core ALIAS guardspeed_core)
target_include_directories(guardspeed_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(guardspeed_core
  PUBLIC ${GMPXX_LIBRARY} gmp nlohmann_json::nlohmann_json
  PRIVATE CGAL::CGAL LibLZMA::LibLZMA)

# The facade and the report writers sit above the core, the roadmap and the solvers.
add_library(guardspeed_app guard_front.cpp merge_cells.cpp pipeline.cpp prove_strategy.cpp replan.cpp simulate.cpp strategy.cpp verify_strategy.cpp
                           write_certificate.cpp write_front.cpp
                           write_animation.cpp write_json.cpp write_svg.cpp)
target_link_libraries(guardspeed_app PUBLIC guardspeed_core guardspeed_roadmap guardspeed_solvers Threads::Threads)

add_executable(guardspeed cli/main.cpp)
target_link_libraries(guardspeed PRIVATE guardspeed_app CLI11::CLI11)
set_target_properties(guardspeed PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
