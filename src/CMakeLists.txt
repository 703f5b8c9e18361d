add_library(rrl STATIC
  hinf/game_riccati.cc
  io/files.cc
  io/memory.cc
  io/output.cc
  search/boundary.cc
)
add_library(rrl::rrl ALIAS rrl)
target_include_directories(rrl PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rrl PUBLIC Eigen3::Eigen Ceres::ceres NLopt::nlopt nlohmann_json::nlohmann_json Threads::Threads)
target_compile_features(rrl PUBLIC cxx_std_17)
target_compile_options(rrl PRIVATE -Wall -Wextra)
