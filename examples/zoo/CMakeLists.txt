# The zoo (examples/zoo/main.cc): plants nobody tuned, one program `zoo PLANT SUBCOMMAND`, built
# into the build's bin/ with the experiments' out-of-memory guard (experiments/memory_guard.cc).
# tests/examples/zoo_test.cc checks the plants, problems and recipes.
if(TARGET rrl_cli)
  add_executable(zoo main.cc ${PROJECT_SOURCE_DIR}/experiments/memory_guard.cc)
  target_link_libraries(zoo PRIVATE rrl::rrl rrl::cli)
  target_compile_options(zoo PRIVATE -Wall -Wextra)
endif()
