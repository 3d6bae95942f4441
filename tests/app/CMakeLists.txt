# Contract tests of the command line: bad input is refused with exit code 2
# and a one-line message naming the file and key; runs write their files;
# restarts continue bitwise.
set(_env "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1")
file(GLOB _bad CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bad_cases/*.yaml)
foreach(case ${_bad})
  get_filename_component(_name ${case} NAME_WE)
  add_test(NAME app.refuses.${_name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expect_refusal.sh $<TARGET_FILE:velarium> ${case})
  set_tests_properties(app.refuses.${_name} PROPERTIES ENVIRONMENT "${_env}" LABELS "mpi1;contract" TIMEOUT 60)
endforeach()

add_test(NAME app.refuses.missing_file
         COMMAND sh -c "\"$0\" check does_not_exist.yaml 2>&1 | grep -q does_not_exist.yaml; test $(\"$0\" check does_not_exist.yaml >/dev/null 2>&1; echo $?) -eq 2" $<TARGET_FILE:velarium>)
set_tests_properties(app.refuses.missing_file PROPERTIES ENVIRONMENT "${_env}" LABELS "mpi1;contract")

add_test(NAME app.run_and_restart
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_and_restart.sh $<TARGET_FILE:velarium>
                 ${CMAKE_CURRENT_SOURCE_DIR}/small_channel.yaml ${CMAKE_CURRENT_BINARY_DIR}/restart)
set_tests_properties(app.run_and_restart PROPERTIES ENVIRONMENT "${_env}" LABELS "mpi1;contract" TIMEOUT 300)

# The same contract for a coupled run (fluid + membrane + immersed boundary),
# which also writes the membrane with its per-element Cp and the markers.
add_test(NAME app.immersed_run_and_restart
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_and_restart.sh $<TARGET_FILE:velarium>
                 ${CMAKE_CURRENT_SOURCE_DIR}/immersed_membrane.yaml ${CMAKE_CURRENT_BINARY_DIR}/immersed_restart
                 0.5 1.0 coupling.csv fields/membrane.xmf fields/markers.xmf)
set_tests_properties(app.immersed_run_and_restart PROPERTIES ENVIRONMENT "${_env}" LABELS "mpi1;contract" TIMEOUT 300)

add_test(NAME app.immersed_divergence
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expect_divergence.sh $<TARGET_FILE:velarium>
                 ${CMAKE_CURRENT_SOURCE_DIR}/immersed_membrane.yaml ${CMAKE_CURRENT_BINARY_DIR}/immersed_divergence)
set_tests_properties(app.immersed_divergence PROPERTIES ENVIRONMENT "${_env}" LABELS "mpi1;contract" TIMEOUT 120)

add_test(NAME app.docs_up_to_date
         COMMAND sh -c "\"$0\" schema | diff -u \"$1\" -" $<TARGET_FILE:velarium> ${PROJECT_SOURCE_DIR}/docs/config.md)
set_tests_properties(app.docs_up_to_date PROPERTIES ENVIRONMENT "${_env}" LABELS "mpi1;contract")

# Structure-only (membrane) runs: the output contract and the cases/ files
# against their analytic values.
add_test(NAME app.structure_run_and_restart
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/structure_run_and_restart.sh $<TARGET_FILE:velarium>
                 ${CMAKE_CURRENT_SOURCE_DIR}/small_membrane.yaml ${CMAKE_CURRENT_BINARY_DIR}/structure_restart)
set_tests_properties(app.structure_run_and_restart PROPERTIES ENVIRONMENT "${_env}" LABELS "mpi1;contract" TIMEOUT 300)
add_test(NAME app.structure_cases
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/structure_cases.sh $<TARGET_FILE:velarium>
                 ${PROJECT_SOURCE_DIR}/cases ${CMAKE_CURRENT_BINARY_DIR}/structure_cases)
set_tests_properties(app.structure_cases PROPERTIES ENVIRONMENT "${_env}" LABELS "mpi1;contract" TIMEOUT 300)

# The showcase cases (hanging roof, tent in gusts) start as shipped, coarser.
add_test(NAME app.showcase_cases
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/showcase_cases.sh $<TARGET_FILE:velarium>
                 ${PROJECT_SOURCE_DIR}/cases ${CMAKE_CURRENT_BINARY_DIR}/showcase_cases)
set_tests_properties(app.showcase_cases PROPERTIES ENVIRONMENT "${_env}" LABELS "mpi1;contract" TIMEOUT 600)

# Coupled runs built from a case: the membrane carries the body force and
# deflects as in statics; 1 == 2 ranks; restart bitwise.
velarium_test(app_immersed_run SOURCES test_immersed_run.cpp LIBS velarium_app velarium_test_main RANKS 1 2 TIMEOUT 600)
target_compile_definitions(app_immersed_run PRIVATE VELARIUM_TEST_APP_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# Every shipped case passes `velarium check` (the checks a run makes before
# its first step), so a schema change cannot leave a case behind.
file(GLOB _shipped CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cases/*.yaml)
foreach(case ${_shipped})
  get_filename_component(_name ${case} NAME_WE)
  add_test(NAME app.case_checks.${_name} COMMAND $<TARGET_FILE:velarium> check ${case})
  set_tests_properties(app.case_checks.${_name} PROPERTIES ENVIRONMENT "${_env}" LABELS "mpi1;contract" TIMEOUT 120)
endforeach()

# Every named obstacle's force and moment are columns of timeseries.csv.
velarium_test(app_obstacle_loads SOURCES test_obstacle_loads.cpp LIBS velarium_app velarium_test_main RANKS 1 2 TIMEOUT 120)

# The wind-tunnel bench runs on a small box and reports its parts (its
# numbers are speed, measured by the bench itself, not asserted here).
add_test(NAME app.bench_wind_tunnel_runs
         COMMAND sh -c "\"$0\" bench --wind-tunnel --cells 32 --block 16 --steps 8 --json | jq -e '.bulk_ns_per_cell > 0 and .tunnel_ns_per_cell > 0 and .steps == 8 and .sponge_cells > 0 and .obstacle_links > 0 and .bulk_placement > -1 and (.overhead_quartiles | length == 3 and .[0] <= .[1] and .[1] <= .[2])'" $<TARGET_FILE:velarium>)
set_tests_properties(app.bench_wind_tunnel_runs PROPERTIES ENVIRONMENT "${_env}" LABELS "mpi1;contract" TIMEOUT 120)
# --without leaves parts out (what each costs is the difference of two runs).
add_test(NAME app.bench_wind_tunnel_without
         COMMAND sh -c "\"$0\" bench --wind-tunnel --cells 32 --block 16 --steps 8 --json --without obstacles,sponge,turbulence | jq -e '.obstacle_links == 0 and .sponge_cells == 0 and .tunnel_ns_per_cell > 0'" $<TARGET_FILE:velarium>)
set_tests_properties(app.bench_wind_tunnel_without PROPERTIES ENVIRONMENT "${_env}" LABELS "mpi1;contract" TIMEOUT 120)
# --forced: the forced kernel, its bound counting the three force reads
# per cell (2 Q + 3 values instead of 2 Q).
add_test(NAME app.bench_forced
         COMMAND sh -c "\"$0\" bench --forced --cells 32 --block 16 --steps 8 --json | jq -e '.forced == true and .mlups > 0 and ((.bound_mlups * 41 * 8 / 1000 - .bandwidth_gbs) | fabs) < 0.01 * .bandwidth_gbs'" $<TARGET_FILE:velarium>)
set_tests_properties(app.bench_forced PROPERTIES ENVIRONMENT "${_env}" LABELS "mpi1;contract" TIMEOUT 120)
add_test(NAME app.bench_forced_not_wind_tunnel COMMAND velarium bench --steps 4 --wind-tunnel --forced)
set_tests_properties(app.bench_forced_not_wind_tunnel PROPERTIES ENVIRONMENT "${_env}" LABELS "mpi1;contract" TIMEOUT 60
                     PASS_REGULAR_EXPRESSION "not with --wind-tunnel")
add_test(NAME app.bench_without_needs_wind_tunnel COMMAND velarium bench --steps 4 --without sponge)
set_tests_properties(app.bench_without_needs_wind_tunnel PROPERTIES ENVIRONMENT "${_env}" LABELS "mpi1;contract" TIMEOUT 60
                     PASS_REGULAR_EXPRESSION "only with --wind-tunnel")

