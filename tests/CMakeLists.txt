include(GoogleTest)

# The unit tests mirror the source: tests/<layer>/<unit>_test.cc tests include/rrl/<layer>/<unit>.h
# (a layer's tests may share a header beside them), and each layer's files are one executable,
# <layer>_tests, whose cases are registered with ctest by name. SOURCES: the files; LIBS: more
# libraries than rrl and GoogleTest.
function(rrl_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;ENVIRONMENT" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE rrl::rrl GTest::gtest GTest::gtest_main ${T_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  if(T_ENVIRONMENT)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${T_ENVIRONMENT}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

rrl_add_test(plant_tests SOURCES plant/plant_test.cc)
rrl_add_test(approx_tests SOURCES approx/ngnet_test.cc)
rrl_add_test(reward_tests SOURCES reward/costs_test.cc)
rrl_add_test(hinf_tests SOURCES hinf/game_riccati_test.cc)
rrl_add_test(problem_tests SOURCES problem/linear_game_test.cc)
rrl_add_test(recipes_tests SOURCES recipes/recipes_test.cc)

# An outside project built against an installed copy of rrl (find_package(rrl CONFIG)).
add_test(NAME InstallConsumer.BuildsAgainstInstalledPackage
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer/run.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_BINARY_DIR}/install_consumer)
# The same outside plant in a parent project that takes rrl by add_subdirectory, without
# GoogleTest, CLI11 or Google Benchmark: only the library is built.
if(NOT RRL_SANITIZE)
  add_test(NAME SubdirectoryConsumer.BuildsWithRrlAsASubproject
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/subdirectory_consumer/run.sh
                   ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/subdirectory_consumer)
  set_tests_properties(SubdirectoryConsumer.BuildsWithRrlAsASubproject PROPERTIES TIMEOUT 600)
endif()
rrl_add_test(learn_tests
             SOURCES learn/learner_test.cc learn/critic_test.cc learn/value_gradient_test.cc
                     learn/model_test.cc learn/controllers_test.cc learn/step_api_test.cc
                     learn/trace_test.cc learn/angle_grid_test.cc learn/greedy_trial_test.cc)
# Its own executable: it replaces the global operator new to count allocations.
rrl_add_test(allocation_test SOURCES learn/allocation_test.cc)
rrl_add_test(random_test SOURCES random_test.cc)

# The experiment programs as a user runs them.
foreach(seed 1 2 3 4 5)
  add_test(NAME LinearHinf.MeetsTargetsWithDefaults.Seed${seed}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/experiment_checks.sh ${CMAKE_BINARY_DIR}/bin linear-targets ${seed})
endforeach()
add_test(NAME Reproducibility.IdenticalForAnyThreadCount
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/experiment_checks.sh ${CMAKE_BINARY_DIR}/bin thread-determinism)
add_test(NAME Evaluate.TestsAgreeWithSingleTrials
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/experiment_checks.sh ${CMAKE_BINARY_DIR}/bin evaluate-tests)
add_test(NAME CartpoleSwingup.DisturbanceMaximaReachTheLearner
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/experiment_checks.sh ${CMAKE_BINARY_DIR}/bin w-max)
add_test(NAME RobustnessSearch.ReportsAFailureAtTheNominalPlant
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/experiment_checks.sh ${CMAKE_BINARY_DIR}/bin search-nominal)

# Bad input to every program: exit code 2, one "NAME: error: ..." line, no stdout, no files left.
if(RRL_BUILD_EXPERIMENTS)
  foreach(entry LinearHinf:linear_hinf PendulumSwingup:pendulum_swingup
                CartpoleSwingup:cartpole_swingup Evaluate:evaluate EvaluateGrid:evaluate_grid
                RobustnessSearch:robustness_search)
    string(REPLACE ":" ";" entry "${entry}")
    list(GET entry 0 test_name)
    list(GET entry 1 program)
    add_test(NAME CliErrors.${test_name}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_errors_test.sh ${CMAKE_BINARY_DIR}
                     ${CMAKE_BINARY_DIR}/bin ${program})
    set_tests_properties(CliErrors.${test_name} PROPERTIES TIMEOUT 300)
  endforeach()
endif()

# Interrupting a learning run: SIGINT/SIGTERM keep the finished controllers and say so, SIGKILL
# leaves only complete files (tests/interrupt_test.sh).
if(RRL_BUILD_EXPERIMENTS)
  foreach(entry Sigint:sigint Sigterm:sigterm Sigkill:sigkill)
    string(REPLACE ":" ";" entry "${entry}")
    list(GET entry 0 test_name)
    list(GET entry 1 which)
    add_test(NAME Interrupt.${test_name}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_test.sh ${CMAKE_BINARY_DIR}/bin
                     ${which})
    set_tests_properties(Interrupt.${test_name} PROPERTIES TIMEOUT 900)
  endforeach()
endif()

# examples/own_plant (docs/TUTORIAL.md): a plant and task defined outside the library, built
# against an installed copy; learns robust (γ = 0.5) and standard value-gradient controllers
# (seeds 1-3, 200 trials) and searches the largest mass each swings up. --expect-robust-wins makes
# it fail unless the robust controllers' mean maximum mass exceeds the standard ones'. That is
# robust, not luck: with these settings and seeds 1-20, every robust controller (8.7-14.4 kg)
# beat every standard one (4.1-5.5 kg), before and after a rounding-level change of the NGnet
# that changed every trajectory; so did 10 seeds each at 300 trials and at γ = 0.25 (5.7-13.9 kg
# against at most 5.4 kg). For fixed seeds and library version the run is deterministic.
# Not in the sanitizer build: the example links the ASan-instrumented librrl.a without the
# sanitizer runtime (scripts/sanitize.sh skips InstallConsumer.* for the same reason).
if(NOT RRL_SANITIZE)
  add_test(NAME OwnPlantExample.BuildsAndRunsAgainstInstalledPackage
           COMMAND bash ${PROJECT_SOURCE_DIR}/examples/own_plant/run.sh ${CMAKE_BINARY_DIR}
                   ${CMAKE_BINARY_DIR}/own_plant_example --expect-robust-wins)
  set_tests_properties(OwnPlantExample.BuildsAndRunsAgainstInstalledPackage PROPERTIES TIMEOUT 600)
endif()
# examples/dc_motor (docs/TUTORIAL.md#11-the-dc-motor-example): the 3-state plant's Jacobians,
# physical properties and default rate rule (dc_motor_test.cc, which includes its header); and
# the example built against an installed copy, learning one standard and one robust controller
# (seed 1, 1000 trials, LearnerSettings{}, the rule's γ) that must each swing up greedily from
# 5π/6 (tests/dc_motor_example.sh; about 60 s on 2 idle cores, most of it building the example).
rrl_add_test(dc_motor_test SOURCES examples/dc_motor_test.cc)
target_include_directories(dc_motor_test PRIVATE ${PROJECT_SOURCE_DIR}/examples/dc_motor)
rrl_add_test(study_tests SOURCES study/diagnose_test.cc study/map_report_test.cc study/learning_test.cc)
# The forwarding headers of 0.3 (CHANGELOG.md): an 0.2 program's includes and names.
rrl_add_test(cli_tests SOURCES cli/forwarding_test.cc LIBS rrl::cli)
if(NOT RRL_SANITIZE)
  add_test(NAME DcMotorExample.LearnsSwingUpWithDefaults
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/dc_motor_example.sh ${CMAKE_BINARY_DIR}
                   ${CMAKE_BINARY_DIR}/dc_motor_example)
  set_tests_properties(DcMotorExample.LearnsSwingUpWithDefaults PROPERTIES TIMEOUT 600)
endif()
# examples/zoo: the untuned plants' Jacobians, unstable goals, energy, bounds and recipes.
rrl_add_test(zoo_test SOURCES examples/zoo_test.cc)
target_include_directories(zoo_test PRIVATE ${PROJECT_SOURCE_DIR}/examples/zoo)
rrl_add_test(search_tests SOURCES search/search_test.cc)
rrl_add_test(run_tests SOURCES run/batch_test.cc)
# GLIBC_TUNABLES: without the thread cache, mallinfo2 counts every chunk a learner takes
# (io/memory_test.cc measures the learners' memory estimate against the heap; a chunk an earlier
# test freed into the cache would be reused unseen).
rrl_add_test(io_tests SOURCES io/controller_test.cc io/output_test.cc io/settings_test.cc
                              io/files_test.cc io/text_test.cc io/memory_test.cc io/sha256_test.cc
                              io/unit_file_test.cc
             ENVIRONMENT GLIBC_TUNABLES=glibc.malloc.tcache_count=0)
target_compile_definitions(io_tests PRIVATE RRL_SCHEMAS_DIR="${PROJECT_SOURCE_DIR}/schemas")

# Hostile paths and environments (docs/RELIABILITY.md): device nodes, FIFOs and symlinks in a
# scratch folder, used run folders, runs at once, failed writes, memory bounds, stop handling,
# refused flags and unclear messages, one ctest per class of tests/hostile_test.sh.
if(RRL_BUILD_EXPERIMENTS)
  file(GLOB hostile_classes CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hostile/*.sh)
  set(classes paths folders memory early silent signals errors)
  foreach(file ${hostile_classes})
    get_filename_component(class ${file} NAME_WE)
    list(APPEND classes ${class})
  endforeach()
  foreach(class ${classes})
    add_test(NAME Hostile.${class}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hostile_test.sh ${CMAKE_BINARY_DIR}/bin ${class})
    set_tests_properties(Hostile.${class} PROPERTIES TIMEOUT 900)
    if(class STREQUAL "mpi")  # mpirun at 2 ranks: not beside the Cluster.* tests
      set_tests_properties(Hostile.${class} PROPERTIES RESOURCE_LOCK cores)
    endif()
    if(RRL_SANITIZE)  # ~20x slower programs: longer bounds for a run and for "up front"
      set_tests_properties(Hostile.${class} PROPERTIES ENVIRONMENT
                           "HOSTILE_TIMEOUT=600;HOSTILE_FAST=30")
    endif()
  endforeach()
endif()

# The library's layers run one way (tests/layers_test.py has the order).
add_test(NAME Layers.IncludesRunDownTheLayers
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers_test.py ${PROJECT_SOURCE_DIR})
add_test(NAME Layers.CheckerCatchesAnUpwardInclude
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers_test.py --self-test)
if(RRL_BUILD_EXPERIMENTS)
  add_test(NAME Version.ProgramsCitationAndPackageAgree
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/version_test.py ${PROJECT_SOURCE_DIR}
                   ${CMAKE_BINARY_DIR}/bin ${PROJECT_BINARY_DIR})
endif()

# The analysis package's own unit tests (no programs run).
add_test(NAME Analysis.UnitTests
         COMMAND /usr/bin/python3 -m unittest discover -s ${PROJECT_SOURCE_DIR}/analysis/tests)

# A function fits on a screen, a file holds one idea (scripts/code_size.py; README, "Layout").
add_test(NAME CodeSize.FunctionsAndFilesWithinTheLimits
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/code_size.py --top 0
                 --max-function 60 --max-file 500 include src experiments examples analysis python
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The programs' file formats (docs/FORMATS.md): their JSON outputs validate against schemas/,
# carry this build's provenance and command line, and their CSV numbers round-trip; broken
# documents are refused (tests/formats_test.py). Needs python3-jsonschema.
if(RRL_BUILD_EXPERIMENTS)
  add_test(NAME Formats.OutputsValidateAndRoundTrip
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/formats_test.py
                   ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR}/schemas)
  set_tests_properties(Formats.OutputsValidateAndRoundTrip PROPERTIES TIMEOUT 120)
endif()

# The H-infinity solver against an outside reference (tests/hinf_reference/): hinf_cases writes
# what rrl computes for JSON problems; the Python test compares it with scipy (P by
# solve_continuous_are, gamma* by its own bisection, the norm by a frequency sweep).
add_executable(hinf_cases hinf_reference/hinf_cases.cc)
target_link_libraries(hinf_cases PRIVATE rrl::rrl nlohmann_json::nlohmann_json)
target_compile_options(hinf_cases PRIVATE -Wall -Wextra)
set_target_properties(hinf_cases PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_test(NAME HinfReference.AgreesWithScipy
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/hinf_reference/test_hinf_reference.py
                 --cases $<TARGET_FILE:hinf_cases>)
set_tests_properties(HinfReference.AgreesWithScipy PROPERTIES TIMEOUT 120)

# The concept checks (plant/, problem/, approx/ concept.h): a three-state plant and problem that
# compile and learn, and three typical mistakes in them, each of which must stop the build with
# the one message that names it (the targets are built only by these tests; one at a time, as
# they share the build tree).
add_executable(concept_correct concepts/correct.cc)
target_link_libraries(concept_correct PRIVATE rrl::rrl)
add_test(NAME Concepts.CorrectThreeStateProblemCompiles COMMAND concept_correct)
foreach(mistake no_name periodic_size state_type)
  add_executable(concept_${mistake} EXCLUDE_FROM_ALL concepts/${mistake}.cc)
  target_link_libraries(concept_${mistake} PRIVATE rrl::rrl)
endforeach()
function(rrl_concept_error_test name mistake message)
  add_test(NAME Concepts.${name}
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target concept_${mistake})
  set_tests_properties(Concepts.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${message}"
                       RESOURCE_LOCK concept_build)
endfunction()
rrl_concept_error_test(MissingNameIsNamed no_name
  "static assertion failed: rrl plant concept [^\n]*static constexpr const char\\* kName")
rrl_concept_error_test(PeriodicOfWrongSizeIsNamed periodic_size
  "static assertion failed: rrl plant concept [^\n]*periodic\\(\\);` is missing or not of kStates")
rrl_concept_error_test(StateOfWrongSizeIsNamed state_type
  "static assertion failed: rrl problem concept [^\n]*initial_state[^\n]*returns another type")

# Studies over MPI ranks (docs/CLUSTER.md): batches, and the programs under mpirun with 1, 2 and
# 3 ranks against one process, kill and resume. Only where rrl was built with MPI and mpirun is
# found; CI runs as root, which OpenMPI refuses unless told.
add_executable(cluster_batch_check run/cluster_batch_check.cc)
target_link_libraries(cluster_batch_check PRIVATE rrl::rrl)
target_include_directories(cluster_batch_check PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(cluster_batch_check PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
find_program(RRL_MPIRUN NAMES mpirun mpiexec)
if(rrl_with_mpi AND RRL_MPIRUN AND RRL_BUILD_EXPERIMENTS)
  foreach(part batches learning table1 gamma grid max-param map resume stop shards)
    add_test(NAME Cluster.${part}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster_test.sh ${CMAKE_BINARY_DIR}
                     ${RRL_MPIRUN} ${part})
    set_tests_properties(Cluster.${part} PROPERTIES TIMEOUT 600 RESOURCE_LOCK cores
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl_vader_single_copy_mechanism=none")
  endforeach()
else()
  add_test(NAME Cluster.Skipped COMMAND ${CMAKE_COMMAND} -E echo
           "skipped: rrl was built without MPI, or mpirun was not found")
endif()
