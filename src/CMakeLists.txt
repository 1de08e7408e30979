add_library(taut
  geom/link.cpp
  geom/segment_distance.cpp
  geom/chain_tree.cpp
  geom/resample.cpp
  io/parse_error.cpp
  io/vect.cpp
  io/tsv.cpp
  io/json_curve.cpp
  io/curve_file.cpp
  thickness/minrad.cpp
  thickness/critical_pairs.cpp
  thickness/thickness.cpp
  thickness/rho_g.cpp
  thickness/smooth_bound.cpp
  catalog/builtin.cpp
  tighten/nnls.cpp
  tighten/rigidity.cpp
  tighten/correction.cpp
  tighten/equilateral.cpp
  topology/isotopy.cpp
  tighten/tighten.cpp
)
add_library(taut::taut ALIAS taut)
target_include_directories(taut PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(taut PUBLIC Eigen3::Eigen PRIVATE SuiteSparse::CHOLMOD fmt::fmt nlohmann_json::nlohmann_json)
target_compile_options(taut PRIVATE -Wall -Wextra -Wpedantic)
set_target_properties(taut PROPERTIES POSITION_INDEPENDENT_CODE ON)
