# Tests in the PETSc harness style: every program or run file ends with a /*TEST ... TEST*/ block that
# tests/harness/petsc_test.py turns into CTest entries compared with PETSc's petscdiff.
include(${CMAKE_SOURCE_DIR}/tests/harness/PetscTests.cmake)

set(unit_targets)
set(unit_tests)
foreach(t kernel eos strength neighbours migrate remedies)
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

add_test(NAME lint_clang_format COMMAND ${CMAKE_SOURCE_DIR}/tests/harness/lint.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(lint_clang_format PROPERTIES SKIP_RETURN_CODE 77 LABELS lint)

# The sanitizer run (share/bootstrap.sh test builds a second tree with -DMCSPH_SANITIZE=ON and runs ctest -L sanitize
# there): the unit tests, two short end-to-end runs (plain MCSPH and the remedies) and the bad-input table, which
# exercises the error paths.
add_custom_target(mcsph_sanitize_targets DEPENDS mcsph ${unit_targets})
set_property(TEST ${unit_tests} high_velocity_coarse hard_cases_remedy_coarse_1us ${bad_input_tests} APPEND PROPERTY LABELS sanitize)
