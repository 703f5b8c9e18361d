# The Google Benchmark program (issue 9): hot paths of the plants, the NGnet and the learners.
# Built with the project, not registered with ctest: run build/bin/rrl_benchmarks by hand
# (docs/PERFORMANCE.md gives the command and the numbers).
add_executable(rrl_benchmarks benchmarks.cc)
target_link_libraries(rrl_benchmarks PRIVATE rrl::rrl benchmark::benchmark)
target_compile_options(rrl_benchmarks PRIVATE -Wall -Wextra)
