# `cmake --build build --target experiments` builds just these (scripts/reproduce.sh).
add_custom_target(experiments)

# rrl_add_experiment(NAME [SOURCE...]): the program NAME from NAME.cc and the other sources.
function(rrl_add_experiment name)
  add_executable(${name} ${name}.cc memory_guard.cc ${ARGN})
  add_dependencies(experiments ${name})
  target_link_libraries(${name} PRIVATE rrl::cli)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  # Installed as rrl-NAME (rrl-evaluate, rrl-pendulum_swingup): plain names such as `evaluate`
  # would collide with other software on a user's PATH.
  if(RRL_INSTALL)
    install(PROGRAMS $<TARGET_FILE:${name}> DESTINATION ${CMAKE_INSTALL_BINDIR} RENAME rrl-${name})
  endif()
endfunction()

rrl_add_experiment(linear_hinf)
rrl_add_experiment(pendulum_swingup)
rrl_add_experiment(evaluate)
rrl_add_experiment(evaluate_grid)
rrl_add_experiment(robustness_search search_table1.cc)
rrl_add_experiment(cartpole_swingup)
