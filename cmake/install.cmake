# cmake --install: the CLI, libguardspeed.so, the public headers under include/guardspeed/, a CMake
# package (find_package(guardspeed) -> guardspeed::guardspeed) and a pkg-config file.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The public headers keep the source tree's folders (they include each other as "stage/file.h",
# and the roadmap's and solvers' headers by name, all from include/guardspeed/).
set(GUARDSPEED_PUBLIC_HEADERS
  src/guardspeed.h src/error.h src/types.h src/pipeline.h src/plan_types.h src/strategy/plan_mobile_guard.h
  src/geometry/exact_geometry.h src/strategy/strategy.h src/strategy/prove_strategy.h
  src/strategy/verify_strategy.h src/strategy/replan.h src/merge/merge_cells.h src/merge/guard_front.h
  src/report/write_json.h src/report/write_svg.h src/partition/cut_holes.h src/cover/static_cover.h
  src/io/validate_polygon.h src/stop.h src/report/output_files.h src/report/write_geojson.h src/report/write_front.h
  src/report/write_certificate.h)
foreach(header ${GUARDSPEED_PUBLIC_HEADERS})
  get_filename_component(folder ${header} DIRECTORY)
  string(REGEX REPLACE "^src/?" "" folder "${folder}")
  install(FILES ${PROJECT_SOURCE_DIR}/${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/guardspeed/${folder})
endforeach()
install(FILES ${PROJECT_SOURCE_DIR}/roadmap/ompl_roadmap.h ${PROJECT_SOURCE_DIR}/solvers/speed_program.h
              ${PROJECT_BINARY_DIR}/generated/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/guardspeed)

install(TARGETS guardspeed RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS guardspeed_library EXPORT guardspeedTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT guardspeedTargets NAMESPACE guardspeed:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/guardspeed)

if(GUARDSPEED_BUILD_PYTHON)
  set(GUARDSPEED_PYTHON_DIR "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages"
      CACHE STRING "Where cmake --install puts the Python module (relative to the prefix)")
  install(TARGETS guardspeed_python LIBRARY DESTINATION ${GUARDSPEED_PYTHON_DIR}/guardspeed)
  install(FILES ${PROJECT_SOURCE_DIR}/src/python/guardspeed/__init__.py ${PROJECT_SOURCE_DIR}/src/python/guardspeed/py.typed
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
