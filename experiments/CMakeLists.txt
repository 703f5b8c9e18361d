# `cmake --build build --target experiments` builds just these (scripts/reproduce.sh).
add_custom_target(experiments)

function(rrl_add_experiment name)
  add_executable(${name} ${name}.cc)
  add_dependencies(experiments ${name})
  target_link_libraries(${name} PRIVATE rrl::rrl CLI11::CLI11 nlohmann_json::nlohmann_json)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
endfunction()

rrl_add_experiment(linear_hinf)
rrl_add_experiment(pendulum_swingup)
rrl_add_experiment(evaluate)
rrl_add_experiment(robustness_search)
rrl_add_experiment(cartpole_swingup)
