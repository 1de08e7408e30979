find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(taut_tests
  support/finite_difference_test.cpp
  geom/link_test.cpp
  geom/segment_distance_test.cpp
  geom/chain_tree_test.cpp
  geom/cone_test.cpp
  geom/resample_test.cpp
  geom/tube_test.cpp
  io/vect_test.cpp
  io/tsv_test.cpp
  io/json_curve_test.cpp
  io/mesh_file_test.cpp
  io/svg_plot_test.cpp
  io/struts_file_test.cpp
  thickness/minrad_test.cpp
  thickness/critical_pairs_test.cpp
  thickness/thickness_test.cpp
  thickness/rho_g_test.cpp
  thickness/smooth_bound_test.cpp
  catalog/builtin_test.cpp
  catalog/generators_test.cpp
  catalog/diagram_curve_test.cpp
  catalog/curve_spec_test.cpp
  cli/make_cli_test.cpp
  cli/mesh_cli_test.cpp
  cli/measure_cli_test.cpp
  tighten/nnls_test.cpp
  tighten/rigidity_test.cpp
  tighten/newton_test.cpp
  tighten/inequality_qp_test.cpp
  tighten/correction_test.cpp
  tighten/equilateral_test.cpp
  tighten/vertex_constraints_test.cpp
  topology/isotopy_test.cpp
  topology/polynomial_test.cpp
  topology/diagram_test.cpp
  topology/pd_code_test.cpp
  topology/projection_test.cpp
  topology/simplify_test.cpp
  topology/alexander_test.cpp
  topology/homfly_test.cpp
  topology/jones_test.cpp
  topology/invariant_table_test.cpp
  topology/identify_test.cpp
  cli/identify_cli_test.cpp
  cli/eta_test.cpp
  tighten/tighten_test.cpp
  relax/tangent_point_test.cpp
  relax/flow_test.cpp
  relax/sobolev_test.cpp
  relax/power_test.cpp
  relax/relax_test.cpp
  tighten/run_directory_test.cpp
  tighten/pipeline_test.cpp
  cli/tighten_cli_test.cpp
  cli/atlas_cli_test.cpp
  cli/relax_cli_test.cpp
  surface/surface_test.cpp
  surface/triangulate_test.cpp
  fem/p2_curve_test.cpp
  fem/assembly_test.cpp
  fem/bending_test.cpp
  fem/constraints_test.cpp
  fem/proximity_test.cpp
  fem/global_curvature_test.cpp
  fem/contacts_test.cpp
  sqp/trial_lu_test.cpp
  sqp/contact_step_test.cpp
  sqp/saddle_system_test.cpp
  sqp/adsorb_test.cpp
  sqp/inflate_test.cpp
  cli/adsorb_cli_test.cpp
  cli/inflate_cli_test.cpp
  atlas/jobs_test.cpp
  atlas/store_test.cpp
  atlas/pool_test.cpp
  atlas/summary_test.cpp
  atlas/settings_test.cpp
  atlas/shipped_test.cpp
  atlas/starts_test.cpp
  report/plots_test.cpp
  report/frames_test.cpp
  report/report_test.cpp
  report/atlas_page_test.cpp
  cli/report_cli_test.cpp
)
target_include_directories(taut_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/apps/taut ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(taut_tests PRIVATE taut GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(taut_tests PRIVATE
  TAUT_DEFAULT_SHARED="${PROJECT_SOURCE_DIR}/../shared"
  TAUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TAUT_CLI="$<TARGET_FILE:taut_cli>")
add_dependencies(taut_tests taut_cli)
gtest_discover_tests(taut_tests DISCOVERY_TIMEOUT 60)

# A consumer project builds against the installed tree through find_package(taut).
add_test(NAME install.find_package_consumer
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${PROJECT_BINARY_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install-test -DPYTHON=${TAUT_PYTHON_EXECUTABLE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run.cmake)
set_tests_properties(install.find_package_consumer PROPERTIES LABELS slow)

# The HTML report in a real browser (issue 7): Debian's chromium, headless, through playwright-core
# (viewer/package.json). Two runs write their reports, then the page test opens both from disk.
if(TAUT_VIEWER)
  set(TAUT_REPORTS ${CMAKE_CURRENT_BINARY_DIR}/browser-reports)
  add_test(NAME report.write_trefoil
    COMMAND taut_cli tighten builtin:trefoil:150 --coarsen 5 --time-limit 10 --report --force -o ${TAUT_REPORTS}/trefoil)
  add_test(NAME report.write_tennis_ball
    COMMAND taut_cli adsorb --scene tennis-ball --report --force -o ${TAUT_REPORTS}/tennis-ball)
  set_tests_properties(report.write_trefoil report.write_tennis_ball PROPERTIES
    FIXTURES_SETUP browser_reports TIMEOUT 600)
  configure_file(${PROJECT_SOURCE_DIR}/viewer/test/report_browser_test.mjs
                 ${PROJECT_BINARY_DIR}/viewer/test/report_browser_test.mjs COPYONLY)
  add_test(NAME report.headless_chromium
    COMMAND ${TAUT_NODE_EXECUTABLE} ${PROJECT_BINARY_DIR}/viewer/test/report_browser_test.mjs
            ${TAUT_REPORTS}/trefoil/report.html ${TAUT_REPORTS}/tennis-ball/report.html
            --screenshots ${TAUT_REPORTS}/screenshots)
  set_tests_properties(report.headless_chromium PROPERTIES
    FIXTURES_REQUIRED browser_reports SKIP_RETURN_CODE 77 TIMEOUT 300)
  # The atlas page of the repository's shipped atlas (data/atlas), against the reference table.
  add_test(NAME report.write_atlas_page
    COMMAND ${CMAKE_COMMAND} -E env TAUT_SHARED=${PROJECT_SOURCE_DIR}/../shared
            bash -c "rm -f '${TAUT_REPORTS}/atlas.html' && mkdir -p '${TAUT_REPORTS}' && '$<TARGET_FILE:taut_cli>' atlas --page '${TAUT_REPORTS}/atlas.html' --shipped '${PROJECT_SOURCE_DIR}/data/atlas' $([ -f '${PROJECT_SOURCE_DIR}/../shared/data/reference_values/ashton2011_ropelength.csv' ] && echo --against '${PROJECT_SOURCE_DIR}/../shared/data/reference_values/ashton2011_ropelength.csv')")
  set_tests_properties(report.write_atlas_page PROPERTIES FIXTURES_SETUP atlas_page TIMEOUT 300)
  configure_file(${PROJECT_SOURCE_DIR}/viewer/test/browser_support.mjs
                 ${PROJECT_BINARY_DIR}/viewer/test/browser_support.mjs COPYONLY)
  configure_file(${PROJECT_SOURCE_DIR}/viewer/test/atlas_browser_test.mjs
                 ${PROJECT_BINARY_DIR}/viewer/test/atlas_browser_test.mjs COPYONLY)
  add_test(NAME report.atlas_page_chromium
    COMMAND ${TAUT_NODE_EXECUTABLE} ${PROJECT_BINARY_DIR}/viewer/test/atlas_browser_test.mjs
            ${TAUT_REPORTS}/atlas.html --screenshots ${TAUT_REPORTS}/screenshots)
  set_tests_properties(report.atlas_page_chromium PROPERTIES
    FIXTURES_REQUIRED atlas_page SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

# taut's STL read by a standard tool (ADMesh): one part, nothing to repair, the same volume.
add_test(NAME mesh.stl_in_admesh
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/stl_admesh_test.sh $<TARGET_FILE:taut_cli> ${CMAKE_CURRENT_BINARY_DIR}/admesh-test)
set_tests_properties(mesh.stl_in_admesh PROPERTIES SKIP_RETURN_CODE 77)

# taut atlas end to end: local pool, mpirun -np 3, kill -9 and resume, bad input, --against.
add_test(NAME atlas.stick_knots_local_mpi_kill
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/atlas/atlas_cli_test.sh $<TARGET_FILE:taut_cli> ${PROJECT_SOURCE_DIR}/../shared
          ${CMAKE_CURRENT_BINARY_DIR}/atlas-test ${PROJECT_SOURCE_DIR}/data/published_ropelength.csv)
# Labelled slow: make check-asan (-LE slow) leaves it out (20 tightenings under ASan take > 10 min).
set_tests_properties(atlas.stick_knots_local_mpi_kill PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE LABELS slow)
add_subdirectory(fuzz)

# The Python module's tests (pytest), on the module in build/python.
if(TAUT_PYTHON)
  add_test(NAME python.pytest
           COMMAND ${TAUT_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;TAUT_CLI=$<TARGET_FILE:taut_cli>;TAUT_DEFAULT_SHARED=${PROJECT_SOURCE_DIR}/../shared;TAUT_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    TIMEOUT 600)
endif()
