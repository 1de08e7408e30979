# The report viewer's bundle (viewer/), compiled in as taut::report::kViewerScript.
include(${PROJECT_SOURCE_DIR}/viewer/viewer.cmake)
add_library(taut
  geom/link.cpp
  geom/segment_distance.cpp
  geom/chain_tree.cpp
  geom/cone.cpp
  geom/resample.cpp
  geom/tube.cpp
  io/parse_error.cpp
  io/vect.cpp
  io/tsv.cpp
  io/json_curve.cpp
  io/curve_file.cpp
  io/mesh_file.cpp
  io/svg_plot.cpp
  io/struts_file.cpp
  io/figure_file.cpp
  io/csv_line.cpp
  thickness/minrad.cpp
  thickness/critical_pairs.cpp
  thickness/thickness.cpp
  thickness/rho_g.cpp
  thickness/smooth_bound.cpp
  catalog/builtin.cpp
  catalog/generators.cpp
  catalog/diagram_curve.cpp
  catalog/curve_spec.cpp
  tighten/nnls.cpp
  tighten/rigidity.cpp
  tighten/newton.cpp
  tighten/inequality_qp.cpp
  tighten/correction.cpp
  tighten/equilateral.cpp
  tighten/vertex_constraints.cpp
  tighten/stage_curves.cpp
  tighten/pipeline.cpp
  tighten/run_directory.cpp
  topology/isotopy.cpp
  topology/polynomial.cpp
  topology/diagram.cpp
  topology/pd_code.cpp
  topology/projection.cpp
  topology/simplify.cpp
  topology/alexander.cpp
  topology/homfly.cpp
  topology/jones.cpp
  topology/invariant_table.cpp
  topology/identify.cpp
  topology/table_build.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/invariant_table_data.cpp
  tighten/tighten.cpp
  relax/tangent_point.cpp
  relax/flow.cpp
  relax/sobolev.cpp
  relax/relax.cpp
  surface/surface.cpp
  surface/triangulate.cpp
  fem/p2_curve.cpp
  fem/assembly.cpp
  fem/bending.cpp
  fem/constraints.cpp
  fem/proximity.cpp
  fem/global_curvature.cpp
  fem/contacts.cpp
  sqp/trial_lu.cpp
  sqp/adsorb.cpp
  sqp/saddle_system.cpp
  sqp/contact_step.cpp
  sqp/scenes.cpp
  sqp/inflate.cpp
  atlas/jobs.cpp
  atlas/store.cpp
  atlas/pool.cpp
  atlas/summary.cpp
  atlas/starts.cpp
  atlas/settings.cpp
  atlas/shipped.cpp
  atlas/run_row.cpp
  report/plots.cpp
  report/frames.cpp
  report/report.cpp
  report/atlas_page.cpp
  report/figures_json.cpp
  ${VIEWER_CPP}
)
add_library(taut::taut ALIAS taut)

# The invariant table (data/invariants.tsv, written by `taut identify-table`) is compiled in.
set(TAUT_TABLE_FILE ${PROJECT_SOURCE_DIR}/data/invariants.tsv)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${TAUT_TABLE_FILE})
if(EXISTS ${TAUT_TABLE_FILE})
  file(READ ${TAUT_TABLE_FILE} TAUT_TABLE_TEXT)
else()
  set(TAUT_TABLE_TEXT "name\talias\tcomponents\tcrossings\torientation\thomfly\talexander\tdeterminant\tlinking\n")
endif()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/invariant_table_data.cpp
     CONTENT "// Generated from data/invariants.tsv by CMake; do not edit.\nnamespace taut::topology {\nextern const char* const kInvariantTableTsv;\nconst char* const kInvariantTableTsv = R\"TAUT(@TAUT_TABLE_TEXT@)TAUT\";\n}\n"
     @ONLY)
target_include_directories(taut PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
find_library(HOMFLY_LIBRARY homfly REQUIRED)
find_library(GC_LIBRARY gc REQUIRED)
find_path(HOMFLY_INCLUDE_DIR homfly.h REQUIRED)
target_include_directories(taut PRIVATE ${HOMFLY_INCLUDE_DIR})
find_package(SQLite3 REQUIRED)
# Figures as PDF and PNG (taut plot -o F.pdf|.png): librsvg renders the SVG plots with cairo.
find_package(PkgConfig REQUIRED)
pkg_check_modules(RSVG REQUIRED IMPORTED_TARGET librsvg-2.0 cairo-pdf cairo-png)
find_package(Threads REQUIRED)
target_link_libraries(taut PUBLIC Eigen3::Eigen Threads::Threads nlohmann_json::nlohmann_json PRIVATE SQLite::SQLite3 PkgConfig::RSVG SuiteSparse::CHOLMOD SuiteSparse::UMFPACK SuiteSparse::KLU muparser::muparser fmt::fmt
                      ${HOMFLY_LIBRARY} ${GC_LIBRARY})
target_compile_options(taut PRIVATE -Wall -Wextra -Wpedantic)
set_target_properties(taut PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The viewer is one long string literal.
set_source_files_properties(${VIEWER_CPP} PROPERTIES COMPILE_OPTIONS -Wno-overlength-strings)
