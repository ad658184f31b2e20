# cmake --install: the CLI, libguardspeed.so, the public headers under include/guardspeed/, a CMake
# package (find_package(guardspeed) -> guardspeed::guardspeed) and a pkg-config file.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The public headers keep the source tree's folders under include/guardspeed/. In the source tree
# they include each other as "stage/file.h" (and the roadmap's, solvers' and generated headers by
# name); the installed copies say <guardspeed/stage/file.h>, so that only include/ goes on a
# consumer's include path and no header of ours (error.h) can shadow a system one.
set(GUARDSPEED_PUBLIC_HEADERS
  src/guardspeed.h src/error.h src/types.h src/pipeline.h src/plan_types.h src/strategy/plan_mobile_guard.h
  src/geometry/exact_geometry.h src/strategy/strategy.h src/strategy/prove_strategy.h
  src/strategy/verify_strategy.h src/strategy/replan.h src/merge/merge_cells.h src/merge/guard_front.h
  src/report/write_json.h src/report/write_svg.h src/partition/cut_holes.h src/cover/static_cover.h
  src/io/read_polygon.h src/io/read_gdal.h src/io/nest_outlines.h src/report/write_plans.h src/report/write_gpkg.h
  src/io/validate_polygon.h src/stop.h src/report/output_files.h src/report/write_geojson.h src/report/write_front.h
  src/report/write_certificate.h src/report/write_html.h src/strategy/simulate.h roadmap/ompl_roadmap.h
  solvers/speed_program.h)
set(GUARDSPEED_PUBLIC_DIR ${PROJECT_BINARY_DIR}/public/guardspeed)
function(guardspeed_public_header source relative)
  file(READ ${source} text)
  string(REGEX REPLACE "#include \"([A-Za-z0-9_./]+)\"" "#include <guardspeed/\\1>" text "${text}")
  file(WRITE ${GUARDSPEED_PUBLIC_DIR}/${relative}.tmp "${text}")
  configure_file(${GUARDSPEED_PUBLIC_DIR}/${relative}.tmp ${GUARDSPEED_PUBLIC_DIR}/${relative} COPYONLY)
  file(REMOVE ${GUARDSPEED_PUBLIC_DIR}/${relative}.tmp)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${source})
  get_filename_component(folder ${relative} DIRECTORY)
  install(FILES ${GUARDSPEED_PUBLIC_DIR}/${relative} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/guardspeed/${folder})
endfunction()
foreach(header ${GUARDSPEED_PUBLIC_HEADERS})
  string(REGEX REPLACE "^(src|roadmap|solvers)/" "" relative "${header}")
  guardspeed_public_header(${PROJECT_SOURCE_DIR}/${header} ${relative})
endforeach()
install(FILES ${PROJECT_BINARY_DIR}/generated/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/guardspeed)

install(TARGETS guardspeed RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(GUARDSPEED_HAVE_GDAL)
  install(TARGETS guardspeed_gdal LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/guardspeed)
endif()
install(TARGETS guardspeed_library EXPORT guardspeedTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT guardspeedTargets NAMESPACE guardspeed:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/guardspeed)

if(GUARDSPEED_BUILD_PYTHON)
  set(GUARDSPEED_PYTHON_DIR "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages"
      CACHE STRING "Where cmake --install puts the Python module (relative to the prefix)")
  install(TARGETS guardspeed_python LIBRARY DESTINATION ${GUARDSPEED_PYTHON_DIR}/guardspeed)
  if(GUARDSPEED_HAVE_GDAL)
    install(TARGETS guardspeed_gdal LIBRARY DESTINATION ${GUARDSPEED_PYTHON_DIR}/guardspeed)
  endif()
  install(FILES ${PROJECT_SOURCE_DIR}/src/python/guardspeed/__init__.py ${PROJECT_SOURCE_DIR}/src/python/guardspeed/dask.py
              ${PROJECT_SOURCE_DIR}/src/python/guardspeed/py.typed
          DESTINATION ${GUARDSPEED_PYTHON_DIR}/guardspeed)
endif()

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/guardspeedConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/guardspeedConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/guardspeed)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/guardspeedConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/guardspeedConfig.cmake ${PROJECT_BINARY_DIR}/guardspeedConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/guardspeed)

# Relocatable: the prefix is found from the .pc file's own place.
file(RELATIVE_PATH GUARDSPEED_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
configure_file(${PROJECT_SOURCE_DIR}/cmake/guardspeed.pc.in ${PROJECT_BINARY_DIR}/guardspeed.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/guardspeed.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
