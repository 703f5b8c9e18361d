# A parent project that pulls rrl in with add_subdirectory and nothing else: run.sh configures it
# without a build type and with GoogleTest, CLI11 and Google Benchmark hidden, as in a project that
# has none of them. rrl must then build only its library, leave the parent's settings alone and
# install nothing of its own.
cmake_minimum_required(VERSION 3.16)
project(rrl_subdirectory_consumer LANGUAGES CXX)
add_subdirectory(${RRL_SOURCE_DIR} rrl)

foreach(target plant_test pendulum_swingup evaluate rrl_benchmarks rrl_cli)
  if(TARGET ${target})
    message(FATAL_ERROR "rrl defined its target ${target} inside a parent project")
  endif()
endforeach()
if(NOT CMAKE_BUILD_TYPE STREQUAL "")
  message(FATAL_ERROR "rrl set the parent's CMAKE_BUILD_TYPE to '${CMAKE_BUILD_TYPE}'")
endif()
if(RRL_INSTALL)
  message(FATAL_ERROR "rrl's install rules are on inside a parent project")
endif()

# The outside plant of tests/install_consumer, now against rrl's source tree.
add_executable(consumer ${RRL_SOURCE_DIR}/tests/install_consumer/main.cc)
target_link_libraries(consumer PRIVATE rrl::rrl)
