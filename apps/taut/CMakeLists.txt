add_executable(taut_cli main.cpp measure_command.cpp tighten_command.cpp identify_command.cpp make_command.cpp mesh_command.cpp plot_command.cpp adsorb_command.cpp inflate_command.cpp report_command.cpp atlas_command.cpp atlas_mpi.cpp relax_command.cpp)
set_target_properties(taut_cli PROPERTIES OUTPUT_NAME taut)
target_link_libraries(taut_cli PRIVATE taut muparser::muparser CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
target_compile_options(taut_cli PRIVATE -Wall -Wextra -Wpedantic)

# Cluster runs of `taut atlas --mpi` (OpenMPI from Debian); without it --mpi says so.
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  target_link_libraries(taut_cli PRIVATE MPI::MPI_CXX)
  target_compile_definitions(taut_cli PRIVATE TAUT_HAVE_MPI)
endif()
