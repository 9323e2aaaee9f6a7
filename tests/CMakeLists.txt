# Tests in the PETSc harness style: every program or run file ends with a /*TEST ... TEST*/ block that
# tests/harness/petsc_test.py turns into CTest entries compared with PETSc's petscdiff.
include(${CMAKE_SOURCE_DIR}/tests/harness/PetscTests.cmake)

foreach(t kernel eos strength neighbours migrate halo conventional)
  add_executable(test_${t} unit/test_${t}.cpp)
  target_link_libraries(test_${t} PRIVATE mcsph_core)
  mcsph_add_petsc_tests(EXE test_${t} FILES unit/test_${t}.cpp LABELS unit TIMEOUT 120)
endforeach()

file(GLOB MCSPH_RUN_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/runs/*.test)
if(MCSPH_RUN_TESTS)
  mcsph_add_petsc_tests(EXE mcsph FILES ${MCSPH_RUN_TESTS} LABELS runs TIMEOUT 600)
endif()

add_subdirectory(harness/selftest)

add_test(NAME plot_scripts COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/share/scripts/selftest_plots.py)
set_tests_properties(plot_scripts PROPERTIES SKIP_RETURN_CODE 77 LABELS scripts)

# Bad input: a clear message and a non-zero exit.
set(expect_error ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_error.sh)
add_test(NAME cli_unknown_case COMMAND ${expect_error} "Unknown case 'nope'.*valid cases: low_velocity, high_velocity, plate_impact" $<TARGET_FILE:mcsph> -mcsph_case nope)
add_test(NAME cli_unknown_material COMMAND ${expect_error} "Unknown material 'unobtainium'; valid materials: aluminium, copper, steel" $<TARGET_FILE:mcsph> -mcsph_case plate_impact -mcsph_target_material unobtainium)
add_test(NAME cli_unused_option_strict COMMAND ${expect_error} "1 option\\(s\\) were not used \\(see above\\) and -mcsph_strict is set" $<TARGET_FILE:mcsph> -mcsph_case plate_impact -mcsph_dx 0.5e-3 -ts_max_steps 1 -mcsph_dxx 1e-3 -mcsph_strict)
add_test(NAME cli_bad_cfl COMMAND ${expect_error} "-mcsph_cfl must lie in" $<TARGET_FILE:mcsph> -mcsph_cfl 3)
add_test(NAME cli_negative_dx COMMAND ${expect_error} "-mcsph_dx must be positive" $<TARGET_FILE:mcsph> -mcsph_case low_velocity -mcsph_dx -1)
add_test(NAME cli_bad_material_override COMMAND ${expect_error} "-mcsph_projectile_rho0 must be positive" $<TARGET_FILE:mcsph> -mcsph_case plate_impact -mcsph_projectile_rho0 -5)
add_test(NAME cli_missing_material_file COMMAND ${expect_error} "Cannot open material table /nonexistent" $<TARGET_FILE:mcsph> -mcsph_material_file /nonexistent)
add_test(NAME cli_bad_view COMMAND ${expect_error} "-mcsph_view_swarm takes hdf5:FILE" $<TARGET_FILE:mcsph> -mcsph_case plate_impact -mcsph_dx 0.5e-3 -ts_max_steps 1 -mcsph_view_swarm out.h5)
add_test(NAME cli_gauges_without_gauges COMMAND ${expect_error} "defines no gauge points" $<TARGET_FILE:mcsph> -mcsph_case plate_impact -mcsph_dx 0.5e-3 -ts_max_steps 1 -mcsph_monitor_gauges)
add_test(NAME cli_diverged_reason COMMAND ${expect_error} "TS diverged \\(DIVERGED_STEP_REJECTED\\): non-finite.*particle id [0-9]+ \\(x, y\\) = .* t = " $<TARGET_FILE:mcsph> -mcsph_case plate_impact -mcsph_dx 0.2e-3 -ts_max_time 2e-6 -ts_dt 2e-7)
add_test(NAME cli_unknown_scheme COMMAND ${expect_error} "Unknown option nope for -mcsph_scheme. Available options: mcsph conventional" $<TARGET_FILE:mcsph> -mcsph_case plate_impact -mcsph_scheme nope)
add_test(NAME cli_conventional_option_with_mcsph COMMAND ${expect_error} "-mcsph_xsph belong to -mcsph_scheme conventional" $<TARGET_FILE:mcsph> -mcsph_case plate_impact -mcsph_xsph 0.5)
add_test(NAME cli_restart_conventional COMMAND ${expect_error} "-mcsph_restart supports -mcsph_scheme mcsph only" $<TARGET_FILE:mcsph> -mcsph_case plate_impact -mcsph_scheme conventional -mcsph_restart nowhere.h5)
add_test(NAME cli_help_lists_options COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/help_lists.sh $<TARGET_FILE:mcsph>)
set_tests_properties(cli_unknown_scheme cli_conventional_option_with_mcsph cli_restart_conventional cli_unknown_case cli_unknown_material cli_unused_option_strict cli_bad_cfl cli_negative_dx cli_bad_material_override cli_missing_material_file cli_bad_view cli_gauges_without_gauges cli_diverged_reason cli_help_lists_options PROPERTIES LABELS cli)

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

# An output path that cannot be written is caught at set-up, before any step (not after hours of running).
add_test(NAME cli_unwritable_metrics_path COMMAND ${expect_error} "Cannot open PetscViewer file: /nonexistent_dir/m.txt" $<TARGET_FILE:mcsph> -mcsph_case plate_impact -mcsph_metrics_view ascii:/nonexistent_dir/m.txt)
add_test(NAME cli_unwritable_output_path COMMAND ${expect_error} "Cannot write the -mcsph_view_swarm file /nonexistent_dir/o.h5: No such file or directory" $<TARGET_FILE:mcsph> -mcsph_case plate_impact -mcsph_view_swarm hdf5:/nonexistent_dir/o.h5)
set_tests_properties(cli_unwritable_metrics_path cli_unwritable_output_path PROPERTIES LABELS cli TIMEOUT 20)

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
