# An outside project that uses rrl only through its installed package: a pendulum driven through
# a DC motor with inductance (3 states: angle, speed, current; the control is the motor voltage),
# its swing-up problem and a recipe that sets no learning rate (dc_motor.h); its command line
# through the package's component cli (rrl::cli, which needs CLI11).
#
#   cmake --install RRL_BUILD --prefix PREFIX
#   cmake -S examples/dc_motor -B BUILD -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build BUILD && BUILD/dc_motor
cmake_minimum_required(VERSION 3.16)
project(rrl_dc_motor LANGUAGES CXX)

# The learners are the hot path: Release unless told otherwise.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(rrl CONFIG REQUIRED COMPONENTS cli)
add_executable(dc_motor main.cc)
target_link_libraries(dc_motor PRIVATE rrl::rrl rrl::cli)
target_compile_options(dc_motor PRIVATE -Wall -Wextra)
