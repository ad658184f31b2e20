# Geometry core, I/O, partition and planning; one folder per stage (geometry/, io/, partition/,
# strategy/, merge/, report/), included as "stage/file.h" from src/. CGAL appears only in
# geometry/triangulate.cpp and geometry/star_region.cpp; everything else uses the plain data of
# types.h.
add_library(guardspeed_core
  geometry/dyadic.cpp
  geometry/exact_geometry.cpp
  geometry/generate_polygon.cpp
  geometry/star_region.cpp
  geometry/triangulate.cpp
  io/nest_outlines.cpp
  io/parse_number.cpp
  io/read_csv.cpp
  io/read_geojson.cpp
  io/read_graphml.cpp
  io/read_pol.cpp
  io/read_polygon.cpp
  io/read_wkt.cpp
  io/sha256.cpp
  io/validate_polygon.cpp
  partition/cut_holes.cpp
  partition/group_quadrilaterals.cpp
  partition/partition.cpp
  partition/quadrilateralize.cpp
  strategy/plan_guards.cpp
  stop.cpp
)
add_library(guardspeed::core ALIAS guardspeed_core)
# GIS formats go through the GDAL plugin (gdal/, a module loaded on first use: linking GDAL into
# the program would cost every run ~70 ms of start-up); the core only finds and loads it.
include(GNUInstallDirs)
target_sources(guardspeed_core PRIVATE io/gdal_loader.cpp io/read_gdal.cpp)
target_compile_definitions(guardspeed_core PRIVATE "GUARDSPEED_PLUGIN_DIR=\"${CMAKE_INSTALL_FULL_LIBDIR}/guardspeed\"")
target_link_libraries(guardspeed_core PRIVATE ${CMAKE_DL_LIBS})
if(GUARDSPEED_HAVE_GDAL)
  target_compile_definitions(guardspeed_core PRIVATE GUARDSPEED_HAVE_GDAL)
  add_library(guardspeed_gdal MODULE gdal/plugin.cpp gdal/read_layer.cpp gdal/write_gpkg.cpp)
  target_include_directories(guardspeed_gdal PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(guardspeed_gdal PRIVATE GDAL::GDAL ${GMPXX_LIBRARY} gmp nlohmann_json::nlohmann_json)
  set_target_properties(guardspeed_gdal PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
                                                   CXX_VISIBILITY_PRESET hidden)
endif()
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.h.in ${PROJECT_BINARY_DIR}/generated/version.h @ONLY)
target_include_directories(guardspeed_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(guardspeed_core
  PUBLIC ${GMPXX_LIBRARY} gmp nlohmann_json::nlohmann_json
  PRIVATE CGAL::CGAL LibLZMA::LibLZMA EXPAT::EXPAT)

# The static cover (the art gallery problem): visibility polygons (CGAL), exact sight tests and
# the integer program (COIN-OR CBC).
add_library(guardspeed_cover
  cover/floor_index.cpp
  cover/set_cover.cpp
  cover/static_cover.cpp
  cover/visibility_polygon.cpp
)
target_link_libraries(guardspeed_cover PUBLIC guardspeed_core Threads::Threads PRIVATE CGAL::CGAL PkgConfig::CBC)

# The orchestrator (pipeline), the data it hands on (plan_types), the mobile planner, the proof,
# the merge and the report writers sit above the core, the roadmap and the solvers.
add_library(guardspeed_app
  merge/guard_front.cpp
  merge/merge_cells.cpp
  pipeline.cpp
  plan_types.cpp
  report/write_animation.cpp
  report/write_certificate.cpp
  report/write_front.cpp
  report/write_geojson.cpp
  report/output_files.cpp
  report/write_json.cpp
  report/write_html.cpp
  report/write_gpkg.cpp
  report/write_plans.cpp
  report/write_svg.cpp
  ${PROJECT_BINARY_DIR}/generated/report/viewer_assets.h
  strategy/plan_mobile_guard.cpp
  strategy/prove_strategy.cpp
  strategy/replan.cpp
  strategy/simulate.cpp
  strategy/strategy.cpp
  strategy/verify_strategy.cpp
)
# The viewer's page (report/viewer/), embedded in the program as byte arrays.
set(viewer_files "kHtml=${CMAKE_CURRENT_SOURCE_DIR}/report/viewer/viewer.html|kCss=${CMAKE_CURRENT_SOURCE_DIR}/report/viewer/viewer.css|kJs=${CMAKE_CURRENT_SOURCE_DIR}/report/viewer/viewer.js")
add_custom_command(
  OUTPUT ${PROJECT_BINARY_DIR}/generated/report/viewer_assets.h
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${PROJECT_BINARY_DIR}/generated/report/viewer_assets.h
          -DNAMESPACE=guardspeed::viewer "-DFILES=${viewer_files}" -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake ${CMAKE_CURRENT_SOURCE_DIR}/report/viewer/viewer.html
          ${CMAKE_CURRENT_SOURCE_DIR}/report/viewer/viewer.css ${CMAKE_CURRENT_SOURCE_DIR}/report/viewer/viewer.js
  COMMENT "Embedding the viewer's page"
  VERBATIM)
target_link_libraries(guardspeed_app PUBLIC guardspeed_core guardspeed_cover guardspeed_roadmap guardspeed_solvers Threads::Threads)

# The installed library: every stage in one shared library, libguardspeed.so, whose interface is
# the plain data of the headers (GMP rationals, nlohmann::json); CGAL, OMPL, Ipopt and NLopt stay
# inside it.
add_library(guardspeed_library SHARED library_version.cpp)
target_link_libraries(guardspeed_library PRIVATE
  -Wl,--whole-archive guardspeed_app guardspeed_cover guardspeed_roadmap guardspeed_solvers guardspeed_core -Wl,--no-whole-archive)
target_link_libraries(guardspeed_library INTERFACE ${GMPXX_LIBRARY} gmp nlohmann_json::nlohmann_json)
target_include_directories(guardspeed_library INTERFACE $<INSTALL_INTERFACE:include>)
target_include_directories(guardspeed_library PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/roadmap
                                                      ${PROJECT_SOURCE_DIR}/solvers ${PROJECT_BINARY_DIR}/generated)
set_target_properties(guardspeed_library PROPERTIES OUTPUT_NAME guardspeed EXPORT_NAME guardspeed
                                                    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

if(GUARDSPEED_BUILD_PYTHON)
  # `import guardspeed`: the stages linked in statically, so the module needs no libguardspeed.so.
  pybind11_add_module(guardspeed_python MODULE NO_EXTRAS python/guardspeed_module.cpp)
  target_link_libraries(guardspeed_python PRIVATE guardspeed_app)
  # The package: build/python/guardspeed/ holds __init__.py (copied) and _guardspeed*.so, so that
  # PYTHONPATH=build/python imports it as installed.
  set_target_properties(guardspeed_python PROPERTIES OUTPUT_NAME _guardspeed
                                                     LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/guardspeed)
  if(GUARDSPEED_HAVE_GDAL)  # the plugin beside the module, as the package installs it
    add_dependencies(guardspeed_python guardspeed_gdal)
    add_custom_command(TARGET guardspeed_python POST_BUILD
                       COMMAND ${CMAKE_COMMAND} -E copy_if_different $<TARGET_FILE:guardspeed_gdal>
                               ${PROJECT_BINARY_DIR}/python/guardspeed/)
  endif()
  foreach(file __init__.py dask.py py.typed)
    configure_file(${CMAKE_CURRENT_SOURCE_DIR}/python/guardspeed/${file} ${PROJECT_BINARY_DIR}/python/guardspeed/${file}
                   COPYONLY)
  endforeach()
endif()

add_executable(guardspeed cli/main.cpp cli/batch.cpp)
target_link_libraries(guardspeed PRIVATE guardspeed_app CLI11::CLI11)
if(GUARDSPEED_HAVE_GDAL)
  add_dependencies(guardspeed guardspeed_gdal)
  add_dependencies(guardspeed_library guardspeed_gdal)
endif()
set_target_properties(guardspeed PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
