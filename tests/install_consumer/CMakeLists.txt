# An outside project that knows rrl only through its installed package.
cmake_minimum_required(VERSION 3.16)
project(rrl_install_consumer LANGUAGES CXX)
find_package(rrl CONFIG REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE rrl::rrl)
