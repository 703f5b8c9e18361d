# An outside project that uses rrl only through its installed package: a plant rrl does not ship
# (a pendulum driven through a linkage whose torque gain depends on the angle), its problem and
# recipe, robust and standard value-gradient learners, and the maximum-mass search on both; its
# command line through the package's component cli (rrl::cli, which needs CLI11).
#
#   cmake --install RRL_BUILD --prefix PREFIX
#   cmake -S examples/own_plant -B BUILD -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build BUILD && BUILD/own_plant
cmake_minimum_required(VERSION 3.16)
project(rrl_own_plant LANGUAGES CXX)

# The learners are the hot path: Release unless told otherwise.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(rrl CONFIG REQUIRED COMPONENTS cli)
add_executable(own_plant main.cc)
target_link_libraries(own_plant PRIVATE rrl::rrl rrl::cli)
target_compile_options(own_plant PRIVATE -Wall -Wextra)
