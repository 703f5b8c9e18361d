add_library(rrl STATIC
  hinf/game_riccati.cc
  io/files.cc
  io/format.cc
  io/memory.cc
  io/output.cc
  io/provenance.cc
  io/sha256.cc
  io/unit_file.cc
  run/batch.cc
  run/cluster.cc
  search/boundary.cc
  search/from_nominal.cc
  study/assignments.cc
  study/ending.cc
  study/grid_axes.cc
  study/learning_run.cc
  study/limits.cc
  study/progress.cc
  study/run_report.cc
  study/search_result.cc
  study/stop.cc
  study/table1.cc
  study/unit_study.cc
  version.cc
)
add_library(rrl::rrl ALIAS rrl)
# rrl_commit.h, rewritten at every build when the commit changes (cmake/commit.cmake).
set(rrl_generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(rrl_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${rrl_generated}/rrl_commit.h
          -P ${PROJECT_SOURCE_DIR}/cmake/commit.cmake
  BYPRODUCTS ${rrl_generated}/rrl_commit.h
  COMMENT "rrl: recording the git commit")
add_dependencies(rrl rrl_commit)
set_source_files_properties(version.cc PROPERTIES
  INCLUDE_DIRECTORIES ${rrl_generated}
  COMPILE_DEFINITIONS "RRL_BUILD_TYPE=\"$<IF:$<CONFIG:>,unspecified,$<CONFIG>>$<$<BOOL:${RRL_SANITIZE}>:+sanitize>\"")
target_include_directories(rrl PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rrl PUBLIC Eigen3::Eigen Ceres::ceres NLopt::nlopt nlohmann_json::nlohmann_json Threads::Threads)
if(rrl_with_mpi)
  target_sources(rrl PRIVATE run/mpi_batch.cc)
  target_link_libraries(rrl PUBLIC MPI::MPI_CXX)
  target_compile_definitions(rrl PRIVATE RRL_WITH_MPI)
endif()
target_compile_features(rrl PUBLIC cxx_std_17)
target_compile_options(rrl PRIVATE -Wall -Wextra)

# rrl_cli (rrl::cli when installed): the programs' command-line pieces, include/rrl/cli/ —
# the program frame, flags and the number rule, mapped onto the studies of include/rrl/study/
# (in rrl). Built where CLI11 is found.
if(TARGET CLI11::CLI11)
  add_library(rrl_cli STATIC
    cli/assignments.cc
    cli/learn_flags.cc
    cli/program.cc
    cli/search_flags.cc
    cli/swing_up_options.cc
    cli/subcommand_alias.cc
    cli/validators.cc
  )
  add_library(rrl::cli ALIAS rrl_cli)
  set_target_properties(rrl_cli PROPERTIES EXPORT_NAME cli)
  target_link_libraries(rrl_cli PUBLIC rrl CLI11::CLI11)
  target_compile_options(rrl_cli PRIVATE -Wall -Wextra)
endif()
