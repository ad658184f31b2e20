include(GoogleTest)

add_executable(guardspeed_tests
  test_read_polygon.cpp
  test_bad_input.cpp
  test_partition.cpp
  test_star_region.cpp
  test_plan_guards.cpp
  test_quadrilateralize.cpp
  test_invariants.cpp
  test_speed_program.cpp
  test_roadmap.cpp
  test_ompl_roadmap.cpp
  test_exact_geometry.cpp
  test_verify_strategy.cpp
  test_merge_cells.cpp
  test_simulate.cpp
  test_holes.cpp
  test_scale_free.cpp
  test_static_cover.cpp
  test_rigorous_speeds.cpp
  kernel_identity.cpp
  test_support.cpp
)
target_link_libraries(guardspeed_tests PRIVATE guardspeed_app CGAL::CGAL mpfr GTest::gtest GTest::gtest_main)
target_compile_definitions(guardspeed_tests PRIVATE GUARDSPEED_DATA_DIR="${GUARDSPEED_DATA_DIR}"
                                                    GUARDSPEED_EXAMPLES_DIR="${CMAKE_SOURCE_DIR}/examples"
                                                    GUARDSPEED_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
# Each test's time limit; the sanitizer build runs about ten times slower (the CI script's
# --timeout does not override a test's own TIMEOUT property, so it is set here).
if(GUARDSPEED_SANITIZE)
  set(GUARDSPEED_TEST_TIMEOUT 2400)
else()
  set(GUARDSPEED_TEST_TIMEOUT 900)
endif()
# With GDAL the tests load the build's plugin (they live a folder below it) and must find it.
set(GUARDSPEED_TEST_ENVIRONMENT "")
if(GUARDSPEED_HAVE_GDAL)
  target_compile_definitions(guardspeed_tests PRIVATE GUARDSPEED_HAVE_GDAL)
  add_dependencies(guardspeed_tests guardspeed_gdal)
  set(GUARDSPEED_TEST_ENVIRONMENT "GUARDSPEED_GDAL_PLUGIN=$<TARGET_FILE:guardspeed_gdal>")
endif()
gtest_discover_tests(guardspeed_tests DISCOVERY_TIMEOUT 120
                     PROPERTIES TIMEOUT ${GUARDSPEED_TEST_TIMEOUT} ENVIRONMENT "${GUARDSPEED_TEST_ENVIRONMENT}")

# Command-line smoke tests: exit codes and one-line errors.
set(GS $<TARGET_FILE:guardspeed>)
set(EX ${CMAKE_SOURCE_DIR}/examples)
add_test(NAME cli.help COMMAND ${GS} --help)
set_tests_properties(cli.help PROPERTIES PASS_REGULAR_EXPRESSION "solve")
add_test(NAME cli.version COMMAND ${GS} --version)
set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "^guardspeed ${PROJECT_VERSION}\n$")
add_test(NAME cli.solve_help COMMAND ${GS} solve --help)
set_tests_properties(cli.solve_help PROPERTIES PASS_REGULAR_EXPRESSION "--evader-speed.*--json.*--svg")
add_test(NAME cli.solve_example COMMAND ${GS} solve ${EX}/office.wkt --json ${CMAKE_CURRENT_BINARY_DIR}/office.json
                                        --svg ${CMAKE_CURRENT_BINARY_DIR}/office.svg)
set_tests_properties(cli.solve_example PROPERTIES PASS_REGULAR_EXPRESSION "guards: [0-9]+")

# Each bad input: exit code 1 and a one-line error that names the problem.
function(guardspeed_bad_cli name regex)
  string(REPLACE ";" "|" args "${ARGN}")
  add_test(NAME cli.bad_input_exits_1.${name} COMMAND ${CMAKE_COMMAND}
           -DGS=${GS} "-DREGEX=${regex}" "-DARGS=${args}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit_1.cmake)
endfunction()
guardspeed_bad_cli(missing_file "cannot open" solve ${CMAKE_CURRENT_BINARY_DIR}/no-such-file.pol)
guardspeed_bad_cli(nested_hole "hole 2 lies inside hole 1" solve ${CMAKE_CURRENT_SOURCE_DIR}/data/nested_hole.wkt)
guardspeed_bad_cli(unknown_extension "unknown format" solve ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt)
guardspeed_bad_cli(bad_format_option "unknown format 'shp'" solve ${EX}/office.wkt --format shp)
guardspeed_bad_cli(negative_speed "evader-speed must be a positive" solve ${EX}/office.wkt --evader-speed -2)
guardspeed_bad_cli(zero_speed "evader-speed must be a positive" solve ${EX}/office.wkt --evader-speed 0)
guardspeed_bad_cli(nan_speed "evader-speed must be a positive" solve ${EX}/office.wkt --evader-speed nan)
guardspeed_bad_cli(non_numeric_speed "evader-speed" solve ${EX}/office.wkt --evader-speed fast)
guardspeed_bad_cli(bad_rule "unknown partition rule" solve ${EX}/office.wkt --partition-rule greedy)
guardspeed_bad_cli(no_subcommand "subcommand")
guardspeed_bad_cli(bad_plan "unknown --plan 'static' \\(auto, cells, cover, fewest\\)" solve ${EX}/office.wkt --plan static)
guardspeed_bad_cli(negative_cover_max_vertices "--cover-max-vertices must not be negative"
                   solve ${EX}/office.wkt --cover-max-vertices -1)
guardspeed_bad_cli(orthogonal_rule_on_a_slanted_polygon "the polygon is not orthogonal"
                   solve ${EX}/office.wkt --partition-rule orthogonal)
guardspeed_bad_cli(orthogonal_rule_with_a_straight_angle "vertex 10 \\(743, -87\\) is a straight angle"
                   solve ${GUARDSPEED_DATA_DIR}/ipa_csv/mapbox-building.csv --partition-rule orthogonal)
guardspeed_bad_cli(self_intersecting "self-intersecting boundary: edge 1-2 and edge 3-0 intersect"
                   solve ${CMAKE_CURRENT_SOURCE_DIR}/data/bowtie.wkt)

# The static cover: delivered at --max-speed-ratio 0 with fewer guards than the cells, proved, with
# its lower bound; above --cover-max-vertices the cell plan is delivered and the summary says so.
add_test(NAME cli.static_cover COMMAND ${GS} solve ${EX}/office.wkt --max-speed-ratio 0)
set_tests_properties(cli.static_cover PROPERTIES PASS_REGULAR_EXPRESSION
  "guards: 9 +\\(the static cover.*static cover: 9 static guards .* proved by [0-9]+ convex pieces; lower bound 9 \\(gap 0\\).*delivered: the static cover \\(9 static guards; the cell plan needs 1[0-9] at V_g\\*/V_e 0\\)")
add_test(NAME cli.static_cover_over_its_vertex_cap COMMAND ${GS} solve ${EX}/office.wkt --plan cover --cover-max-vertices 50)
set_tests_properties(cli.static_cover_over_its_vertex_cap PROPERTIES PASS_REGULAR_EXPRESSION
  "delivered: the cell plan \\(11 guards\\); the static cover was not tried: 72 vertices, above --cover-max-vertices 50; the cell plan is delivered")

# Verification and simulation through the command line: exit 0 when verified, 2 when a plan in
# the final report is not.
function(guardspeed_cli_exit name code regex)
  string(REPLACE ";" "|" args "${ARGN}")
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND}
           -DGS=${GS} -DCODE=${code} "-DREGEX=${regex}" "-DARGS=${args}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit_code.cmake)
endfunction()
set(RS200 ${GUARDSPEED_DATA_DIR}/agplib/randsimple-200-1.pol)
# An iteration count makes an OMPL run repeat exactly (a time budget need not).
string(REPLACE ";" "|" repeat_args "solve;${GUARDSPEED_DATA_DIR}/agplib/randsimple-500-1.pol;--roadmap;informedrrtstar;--ompl-iterations;300;--no-verify")
add_test(NAME cli.ompl_iterations_repeat COMMAND ${CMAKE_COMMAND} -DGS=${GS} "-DARGS=${repeat_args}"
         -DOUT=${CMAKE_CURRENT_BINARY_DIR}/repeat -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_repeat.cmake)
guardspeed_bad_cli(ompl_iterations_with_prmstar "--ompl-iterations does not make prmstar repeat"
                   solve ${EX}/office.wkt --roadmap prmstar --ompl-iterations 100)
guardspeed_bad_cli(negative_ompl_iterations "--ompl-iterations must be between 0"
                   solve ${EX}/office.wkt --ompl-iterations -5)
guardspeed_cli_exit(orthogonal_rule 0 "guards: [0-9]+ .*from 23 pieces, which need 23; floor\\(n/3\\) = 33, floor\\(n/4\\) = 25; 49 convex quadrilaterals.*23 of 23 pieces proved \\(0 re-planned\\), 0 failed, 0 unproved"
                    solve ${GUARDSPEED_DATA_DIR}/agplib/random-100-1.pol --partition-rule orthogonal)
guardspeed_cli_exit(orthogonal_hint 0 "floor\\(n/3\\) = 33\\)\n  \\(an orthogonal polygon: --partition-rule orthogonal"
                    solve ${GUARDSPEED_DATA_DIR}/agplib/random-100-1.pol)
guardspeed_cli_exit(orthogonal_rule_json 0 "\"bounds\": {[^}]*\"orthogonal\": 25"
                    solve ${GUARDSPEED_DATA_DIR}/agplib/random-100-1.pol --partition-rule orthogonal --json -)
guardspeed_cli_exit(verify_replans 0 "verification: 47 of 47 pieces proved \\(2 re-planned\\), 0 failed, 0 unproved; [0-9]+ proof sub-cells; hand-over proved" verify ${RS200})
guardspeed_cli_exit(verify_certificate 0 "\"schema\": \"guardspeed-certificate/3\".*\"subcells\": \\[.*\"triangle\""
                    verify ${RS200} --certificate -)
guardspeed_cli_exit(no_merge 0 "guards: 47 .*47 cells merged none" solve ${RS200} --no-merge)
guardspeed_cli_exit(merge_office 0 "guards: (1[01]|[0-9]) .*from 16 pieces, which need 17"
                    solve ${EX}/office.wkt)
guardspeed_cli_exit(front 0 "guards +V_g\\*/V_e.*\n +[0-9]+ +0\\.000000 +0 .*solve --max-speed-ratio 0   \\(the static cover\\)\n"
                    front ${RS200} --csv ${CMAKE_CURRENT_BINARY_DIR}/front.csv --svg ${CMAKE_CURRENT_BINARY_DIR}/front.svg)
guardspeed_cli_exit(front_json 0 "\"schema\": \"guardspeed-front/1\"" front ${EX}/office.wkt --json -)
guardspeed_bad_cli(bad_max_speed_ratio "--max-speed-ratio must be a number from 0 to 1e12"
                   solve ${EX}/office.wkt --max-speed-ratio -1)
guardspeed_bad_cli(nan_max_speed_ratio "--max-speed-ratio must be a number from 0 to 1e12"
                   solve ${EX}/office.wkt --max-speed-ratio nan)
guardspeed_bad_cli(bad_merge "unknown merge method 'best'" solve ${EX}/office.wkt --merge best)
guardspeed_bad_cli(bad_hole_cuts "unknown --hole-cuts .few." solve ${EX}/office.wkt --hole-cuts few)
guardspeed_bad_cli(cap_without_proof "--max-speed-ratio needs verification" solve ${EX}/office.wkt --no-verify --max-speed-ratio 1)
guardspeed_bad_cli(bad_merge_group "--merge-group must be between 1 and 12" solve ${EX}/office.wkt --merge-group 13)
guardspeed_bad_cli(bad_merge_mobile_group "--merge-mobile-group must be between 0 and 12"
                   solve ${EX}/office.wkt --merge-mobile-group -1)
guardspeed_bad_cli(bad_merge_max_reflex "--merge-max-reflex must be between 1 and 16"
                   solve ${EX}/office.wkt --merge-max-reflex 0)
guardspeed_bad_cli(bad_threads "--threads must be between 0 \\(one per core\\) and 256" solve ${EX}/office.wkt --threads -1)
guardspeed_bad_cli(front_two_stdout "only one output can be '-'" front ${EX}/office.wkt --csv - --json -)
guardspeed_bad_cli(front_best_rule "front plans one partition" front ${EX}/office.wkt --partition-rule best)
guardspeed_bad_cli(bad_partition_rule "unknown partition rule 'fastest'" solve ${EX}/office.wkt --partition-rule fastest)
add_test(NAME cli.solve_best_rule COMMAND ${GS} solve ${EX}/office.wkt --partition-rule best)
set_tests_properties(cli.solve_best_rule PROPERTIES PASS_REGULAR_EXPRESSION
                     "partition rule: [a-z-]+, the best of hybrid [0-9]+ guards at [0-9.e+-]+; fewest-arcs [0-9]+ guards")
guardspeed_bad_cli(output_is_the_input "--json would overwrite the floor plan being read" solve ${EX}/office.wkt --json ${EX}/office.wkt)
guardspeed_bad_cli(two_outputs_one_file "given for both --json and --svg" solve ${EX}/office.wkt --json ${CMAKE_CURRENT_BINARY_DIR}/same.out --svg ${CMAKE_CURRENT_BINARY_DIR}/same.out)
guardspeed_bad_cli(device_output "/dev/full: --svg names a device, not a regular file" solve ${EX}/office.wkt --svg /dev/full)
add_test(NAME cli.stdin COMMAND sh -c "$<TARGET_FILE:guardspeed> solve - --format wkt < ${EX}/office.wkt")
set_tests_properties(cli.stdin PROPERTIES PASS_REGULAR_EXPRESSION "guardspeed solve: <stdin> \\(wkt, n = 72")
guardspeed_bad_cli(stdin_without_format "standard input needs --format" solve -)
guardspeed_cli_exit(simulate_json 0 "\"schema\": \"guardspeed-simulation/1\".*\"in_sight_share\": 1.0"
                    simulate ${EX}/office.wkt --steps 200 --json - -q)
guardspeed_cli_exit(no_replan_exits_2 2 "2 failed.*failed verification" solve ${RS200} --no-replan)
guardspeed_cli_exit(no_verify_exits_2 2 "skipped \\(--no-verify\\)" solve ${RS200} --no-verify)
guardspeed_cli_exit(simulate_seeker 0 "in sight: 100.00% of steps \\(by its own piece.s guard: 100.00%\\).*never lost sight"
                    simulate ${RS200} --intruder shadow-seeker --start-piece 20 --steps 500
                    --animation ${CMAKE_CURRENT_BINARY_DIR}/seeker.svg)
guardspeed_cli_exit(simulate_slow_guards_lose 0 "first loss by its own piece's guard: step [0-9]+"
                    simulate ${RS200} --intruder shadow-seeker --start-piece 20 --steps 500 --speed-factor 0.1)
guardspeed_cli_exit(simulate_sweep 0 "tracking first breaks at factor.*\n +20 +0\\.[0-9]+ +100\\.0%"
                    simulate ${RS200} --sweep --intruder shadow-seeker --start-piece 20 --steps 400)
guardspeed_bad_cli(bad_speed_factor "speed-factor must be a positive" simulate ${EX}/office.wkt --speed-factor 0)
guardspeed_bad_cli(bad_units "unknown --units 'furlong' \\(m, cm, mm, km, ft, in\\)" solve ${EX}/office.wkt --units furlong)
guardspeed_bad_cli(bad_crs "--crs must be EPSG:<code>, e.g. EPSG:25832 \\(got 'WGS84'\\)" solve ${EX}/office.wkt --crs WGS84)
guardspeed_bad_cli(html_with_sweep "--html plays back one run; it does not go with --sweep"
                   simulate ${EX}/office.wkt --sweep --html ${CMAKE_CURRENT_BINARY_DIR}/sweep.html)
guardspeed_bad_cli(bad_intruder "unknown intruder model 'teleporter'" simulate ${EX}/office.wkt --intruder teleporter)
guardspeed_bad_cli(path_without_file "--intruder path needs --path FILE" simulate ${EX}/office.wkt --intruder path)
guardspeed_bad_cli(missing_path_file "cannot open path file" simulate ${EX}/office.wkt --intruder path --path ${CMAKE_CURRENT_BINARY_DIR}/no-such-path.txt)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/through_wall.path "# into the office, then through a wall\n1 12\n30 30\n")
guardspeed_bad_cli(path_through_wall "through_wall.path: path point 2 lies outside the polygon"
                   simulate ${EX}/office.wkt --intruder path --path ${CMAKE_CURRENT_BINARY_DIR}/through_wall.path)
guardspeed_bad_cli(negative_start_piece "start-piece" simulate ${EX}/office.wkt --start-piece -3)
guardspeed_bad_cli(missing_start_piece "--start-piece 99 is not a piece of this plan" simulate ${EX}/office.wkt --start-piece 99)
guardspeed_bad_cli(zero_steps "--steps must be between 1 and" simulate ${EX}/office.wkt --steps 0)
guardspeed_bad_cli(bad_verify_samples "verify-samples must be between" verify ${EX}/office.wkt --verify-samples 3)
guardspeed_bad_cli(bad_ompl_budget "--ompl-budget must be in \\(0, 3600\\] seconds" solve ${EX}/office.wkt --ompl-budget -1)
guardspeed_bad_cli(nan_ompl_budget "--ompl-budget must be in" solve ${EX}/office.wkt --roadmap bitstar --ompl-budget nan)
guardspeed_bad_cli(bad_roadmap "unknown roadmap builder 'astar'" solve ${EX}/office.wkt --roadmap astar)
guardspeed_bad_cli(bad_solver "unknown solver 'newton'" solve ${EX}/office.wkt --solver newton)

# The Python module, through pytest (Debian's python3-pytest) on the system interpreter (not in a
# sanitizer build: the interpreter would need the sanitizers' runtime preloaded).
if(GUARDSPEED_BUILD_PYTHON AND NOT GUARDSPEED_SANITIZE)
  add_test(NAME python.pytest COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
           ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;GUARDSPEED_OFFICE=${EX}/office.wkt;GUARDSPEED_CLI=$<TARGET_FILE:guardspeed>;GUARDSPEED_DATA=${GUARDSPEED_DATA_DIR};GUARDSPEED_SCHEMA=${PROJECT_SOURCE_DIR}/docs/report.schema.json;GUARDSPEED_HAVE_GDAL=$<BOOL:${GUARDSPEED_HAVE_GDAL}>"
    TIMEOUT 600)
  # Faults: signals inside the write, a full disk, read-only folders, the time limit (strace's
  # fault injection; about a minute).
  add_test(NAME python.faults COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
           ${CMAKE_CURRENT_SOURCE_DIR}/faults)
  set_tests_properties(python.faults PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;GUARDSPEED_OFFICE=${EX}/office.wkt;GUARDSPEED_CLI=$<TARGET_FILE:guardspeed>;GUARDSPEED_DATA=${GUARDSPEED_DATA_DIR}"
    TIMEOUT 900 LABELS slow)
  # The Python package through pip, offline, as a user installs it (about two minutes).
  add_test(NAME package.pip COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/pip_install.sh ${PROJECT_SOURCE_DIR}
           ${CMAKE_BINARY_DIR} $<TARGET_FILE:guardspeed>)
  set_tests_properties(package.pip PROPERTIES TIMEOUT 1800 LABELS slow)
  # The independent checker re-checks every test plan's certificate; tampered ones are refused.
  add_test(NAME checker.certificates COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
           ${CMAKE_CURRENT_SOURCE_DIR}/checker)
  set_tests_properties(checker.certificates PROPERTIES
    ENVIRONMENT "GUARDSPEED_CLI=$<TARGET_FILE:guardspeed>;GUARDSPEED_DATA=${GUARDSPEED_DATA_DIR};GUARDSPEED_OFFICE=${EX}/office.wkt;GUARDSPEED_CHECKER=${PROJECT_SOURCE_DIR}/checker/guardspeed_check.py;GUARDSPEED_HAVE_GDAL=$<BOOL:${GUARDSPEED_HAVE_GDAL}>"
    TIMEOUT 1800 LABELS slow)
  # The README's and docs' printed examples, run and compared line by line.
  add_test(NAME docs.examples COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
           ${CMAKE_CURRENT_SOURCE_DIR}/docs)
  set_tests_properties(docs.examples PROPERTIES
    ENVIRONMENT "GUARDSPEED_CLI=$<TARGET_FILE:guardspeed>;GUARDSPEED_ROOT=${PROJECT_SOURCE_DIR}" TIMEOUT 600)
  # The viewer and the SVG pictures in a real browser (headless Chromium, the DevTools protocol).
  find_program(GUARDSPEED_CHROMIUM NAMES chromium chromium-browser google-chrome)
  if(GUARDSPEED_CHROMIUM)
    add_test(NAME browser.viewer COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
             ${CMAKE_CURRENT_SOURCE_DIR}/browser)
    set_tests_properties(browser.viewer PROPERTIES
      ENVIRONMENT "GUARDSPEED_CLI=$<TARGET_FILE:guardspeed>;GUARDSPEED_ROOT=${PROJECT_SOURCE_DIR};GUARDSPEED_OFFICE=${EX}/office.wkt;GUARDSPEED_DATA=${GUARDSPEED_DATA_DIR}"
      TIMEOUT 600)
  else()
    message(STATUS "guardspeed: no Chromium found: the browser tests (tests/browser) are not registered "
                   "(Debian package chromium; .ci/setup installs it)")
  endif()
endif()

# Every input a fuzzer ever crashed on (fuzz/regression), replayed through the same targets.
add_executable(fuzz_replay ${PROJECT_SOURCE_DIR}/fuzz/replay_main.cpp ${PROJECT_SOURCE_DIR}/fuzz/fuzz_targets.cpp)
target_link_libraries(fuzz_replay PRIVATE guardspeed_app)
add_test(NAME fuzz.regression COMMAND fuzz_replay ${PROJECT_SOURCE_DIR}/fuzz/regression)
set_tests_properties(fuzz.regression PROPERTIES TIMEOUT 600)

# The installed package, used by a project of its own (find_package, and pkg-config); not in a
# sanitizer build, whose library needs the sanitizers' runtime in the consumer too.
if(NOT GUARDSPEED_SANITIZE)
add_test(NAME package.consumer COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR}
         -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer
         -DPLAN=${EX}/office.wkt -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
set_tests_properties(package.consumer PROPERTIES TIMEOUT 600)
endif()
