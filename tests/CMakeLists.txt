# Tests in the PETSc harness style: every program or run file ends with a /*TEST ... TEST*/ block that
# tests/harness/petsc_test.py turns into CTest entries compared with PETSc's petscdiff.
include(${CMAKE_SOURCE_DIR}/tests/harness/PetscTests.cmake)

set(unit_targets)
set(unit_tests)
foreach(t kernel eos strength neighbours migrate halo conventional remedies registry)
  add_executable(test_${t} unit/test_${t}.cpp)
  target_link_libraries(test_${t} PRIVATE mcsph_core)
  mcsph_add_petsc_tests(EXE test_${t} FILES unit/test_${t}.cpp LABELS unit TIMEOUT 120 TESTS_VARIABLE names)
  list(APPEND unit_targets test_${t})
  list(APPEND unit_tests ${names})
endforeach()

file(GLOB MCSPH_RUN_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/runs/*.test)
if(MCSPH_RUN_TESTS)
  mcsph_add_petsc_tests(EXE mcsph FILES ${MCSPH_RUN_TESTS} LABELS runs TIMEOUT 600)
endif()

# Full-resolution hard cases (README "Numerical stability"): minutes each, so registered only on request:
#   cmake -DMCSPH_PERF_TESTS=ON <build> && ctest -L perf     (one at a time on a shared machine: -j1)
option(MCSPH_PERF_TESTS "Register the full-resolution hard-case runs (label perf)" OFF)
if(MCSPH_PERF_TESTS)
  mcsph_add_petsc_tests(EXE mcsph FILES perf/hard_cases_full.test LABELS perf TIMEOUT 3600)
endif()

add_subdirectory(harness/selftest)

add_test(NAME plot_scripts COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/share/scripts/selftest_plots.py)
set_tests_properties(plot_scripts PROPERTIES SKIP_RETURN_CODE 77 LABELS scripts)

# Bad input: a clear message and a non-zero exit, never a crash. One test per row of cli/bad_input.table
# ("name | regex | args"; see its header), so adding a case is adding a line.
set(expect_error ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_error.sh)
set(bad_input_table ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input.table)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${bad_input_table})
# Semicolons and square brackets would upset CMake's list splitting: carry them as placeholders (a row itself may
# not hold a semicolon, which would split its arguments).
file(READ ${bad_input_table} bad_input_text)
string(REPLACE ";" "<sc>" bad_input_text "${bad_input_text}")
string(REPLACE "[" "<lb>" bad_input_text "${bad_input_text}")
string(REPLACE "]" "<rb>" bad_input_text "${bad_input_text}")
string(REPLACE "\n" ";" bad_input_rows "${bad_input_text}")
set(bad_input_tests)
foreach(row IN LISTS bad_input_rows)
  string(REPLACE "<lb>" "[" row "${row}")
  string(REPLACE "<rb>" "]" row "${row}")
  if(row MATCHES "^[ \t]*(#|$)")
    continue()
  endif()
  if(row MATCHES "<sc>")
    message(FATAL_ERROR "${bad_input_table}: no semicolon in a row (write . in a regex): ${row}")
  endif()
  if(NOT row MATCHES "^([A-Za-z0-9_]+) \\| (.+) \\| (.+)$")
    message(FATAL_ERROR "${bad_input_table}: expected 'name | regex | args', got: ${row}")
  endif()
  set(name cli_${CMAKE_MATCH_1})
  string(STRIP "${CMAKE_MATCH_2}" regex)
  separate_arguments(args UNIX_COMMAND "${CMAKE_MATCH_3}")
  if(TEST ${name})
    message(FATAL_ERROR "${bad_input_table}: duplicate row ${name}")
  endif()
  add_test(NAME ${name} COMMAND ${expect_error} "${regex}" $<TARGET_FILE:mcsph> ${args})
  list(APPEND bad_input_tests ${name})
endforeach()
set_tests_properties(${bad_input_tests} PROPERTIES LABELS "cli;bad_input" TIMEOUT 30)

# Evidence that plain MCSPH is not stable at 6 km/s (README "Numerical stability"): at dL = 0.18 mm the default
# scheme loses half its energy (measured at 4.24 us, with rho up to 12 rho0 and particles 5e-4 dx apart) and the run
# ends diverged. If this starts passing the README is wrong; the remedy is tested in runs/hard_cases.test.
add_test(NAME hard_high_velocity_6000_mcsph_fails COMMAND ${expect_error} "TS diverged \\(DIVERGED_STEP_REJECTED\\): (energy error .* exceeds -mcsph_stability_max_energy_error|non-finite)" $<TARGET_FILE:mcsph> -mcsph_case high_velocity -mcsph_velocity 6000 -mcsph_dx 0.18e-3 -mcsph_strict)
set_tests_properties(hard_high_velocity_6000_mcsph_fails PROPERTIES LABELS "runs;hard" TIMEOUT 600)

add_test(NAME cli_help_lists_options COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/help_lists.sh $<TARGET_FILE:mcsph>)
set_tests_properties(cli_help_lists_options PROPERTIES LABELS cli)

add_test(NAME output_hdf5_xdmf COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_output.py $<TARGET_FILE:mcsph> ${CMAKE_CURRENT_BINARY_DIR}/output_check)
set_tests_properties(output_hdf5_xdmf PROPERTIES SKIP_RETURN_CODE 77 LABELS cli)
# A checkpoint written on 3 ranks restarts on 1, 3 and 4 ranks to the uninterrupted run's metrics.
add_test(NAME restart_other_rank_counts COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_restart_ranks.py ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:mcsph> ${CMAKE_CURRENT_BINARY_DIR}/restart_ranks_check)
set_tests_properties(restart_other_rank_counts PROPERTIES LABELS cli PROCESSORS 4 TIMEOUT 180)
# A rank region thinner than one kernel support (here 4 process rows over 3 neighbour cells) stops with a clear message.
add_test(NAME cli_rank_region_too_thin COMMAND ${expect_error} "Rank region thinner than one kernel support: process row 0 of 4 owns 0 of the 3 neighbour cells" ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe -n 4 $<TARGET_FILE:mcsph> -mcsph_case plate_impact -mcsph_dx 0.4e-3 -mcsph_plate_impact_rows 9 -da_processors_x 1 -da_processors_y 4 -ts_max_steps 1)
set_tests_properties(cli_rank_region_too_thin PROPERTIES LABELS cli PROCESSORS 4 TIMEOUT 60)
# One HDF5 file written collectively on 3 ranks holds what one rank writes (read in particle-id order).
add_test(NAME output_parallel_hdf5 COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_parallel_output.py ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:mcsph> ${CMAKE_CURRENT_BINARY_DIR}/output_parallel_check)
set_tests_properties(output_parallel_hdf5 PROPERTIES SKIP_RETURN_CODE 77 LABELS cli PROCESSORS 3 TIMEOUT 120)

add_test(NAME lint_clang_format COMMAND ${CMAKE_SOURCE_DIR}/tests/harness/lint.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(lint_clang_format PROPERTIES SKIP_RETURN_CODE 77 LABELS lint)

# The study driver end to end on a tiny study (two resolutions and a scheme knob, short bars, 0.4 us).
add_test(NAME study_driver_tiny COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_study.py $<TARGET_FILE:mcsph>)
set_tests_properties(study_driver_tiny PROPERTIES SKIP_RETURN_CODE 77 LABELS scripts TIMEOUT 300)

# Scenes and the effects pipeline (README "Scenes"): a paper case written as a scene gives the same particles and
# results as the named case; forcing off an effect the scene needs, a bad region and overlapping bodies are errors.
add_test(NAME scene_high_velocity_same_as_case COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/same_metrics.py $<TARGET_FILE:mcsph> particles,steps,energy_error_rel,momentum_error_rel,min_pair_distance_rel,max_density_ratio,low_neighbour_fraction_max
  -mcsph_case high_velocity -mcsph_dx 0.4e-3 -ts_max_time 0.5e-6 -- -options_file ${CMAKE_SOURCE_DIR}/options/scenes/high_velocity_as_scene.opts -mcsph_projectile_dx 0.4e-3 -mcsph_target_dx 0.4e-3 -mcsph_scene_end_time 0.5e-6)
set(scene_sod -options_file ${CMAKE_SOURCE_DIR}/options/scenes/sod.opts)
add_test(NAME cli_effect_off_needed COMMAND ${expect_error} "-mcsph_effect_energy off: the scene needs it \\(bodies: left, right, wall_left, wall_right\\); their EOS depends on e" $<TARGET_FILE:mcsph> ${scene_sod} -mcsph_effect_energy off)
add_test(NAME cli_effect_strength_off_needed COMMAND ${expect_error} "-mcsph_effect_strength off: the scene needs it \\(bodies: projectile, target\\); make those bodies fluids" $<TARGET_FILE:mcsph> -mcsph_case plate_impact -mcsph_effect_strength off)
add_test(NAME cli_scene_bad_shape COMMAND ${expect_error} "-mcsph_left_shape 'rectangle 0 1 0': rectangle needs 4 numbers" $<TARGET_FILE:mcsph> ${scene_sod} -mcsph_left_shape "rectangle 0 1 0")
add_test(NAME cli_scene_overlap COMMAND ${expect_error} "Scene bodies left and right overlap" $<TARGET_FILE:mcsph> ${scene_sod} -mcsph_left_shape "rectangle -0.5 0.1 0 0.05")
add_test(NAME cli_scene_no_bodies COMMAND ${expect_error} "-mcsph_case scene needs -mcsph_scene_bodies" $<TARGET_FILE:mcsph> -mcsph_case scene)
add_test(NAME cli_unknown_eos COMMAND ${expect_error} "Unknown option nope for -mcsph_target_eos. Available options: mie_gruneisen linear ideal_gas" $<TARGET_FILE:mcsph> -mcsph_case plate_impact -mcsph_target_eos nope)
set_tests_properties(scene_high_velocity_same_as_case cli_effect_off_needed cli_effect_strength_off_needed cli_scene_bad_shape cli_scene_overlap cli_scene_no_bodies cli_unknown_eos PROPERTIES LABELS cli TIMEOUT 120)

# Checkpoint and restart: bit-identical continuation, SIGINT/SIGTERM, a killed run, bad restart files
# (tests/cli/check_restart.py says what each mode checks and why).
foreach(mode identical signal killed bad)
  add_test(NAME restart_${mode} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_restart.py $<TARGET_FILE:mcsph> ${CMAKE_CURRENT_BINARY_DIR}/restart_check ${mode})
  set_tests_properties(restart_${mode} PROPERTIES SKIP_RETURN_CODE 77 LABELS cli TIMEOUT 180)
endforeach()

# The sanitizer run (share/bootstrap.sh test builds a second tree with -DMCSPH_SANITIZE=ON and runs ctest -L sanitize
# there): the unit tests, two short end-to-end runs (plain MCSPH and the remedies) and the bad-input table, which
# exercises the error paths.
add_custom_target(mcsph_sanitize_targets DEPENDS mcsph ${unit_targets})
set_property(TEST ${unit_tests} high_velocity_coarse hard_cases_remedy_coarse_1us ${bad_input_tests} APPEND PROPERTY LABELS sanitize)
