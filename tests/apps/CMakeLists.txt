# Each command-line test is a bash script in this folder, run from the source root:
#   subgrade_cli_test(NAME SCRIPT [TIMEOUT SECONDS] ARGS ...)
function(subgrade_cli_test name script)
  cmake_parse_arguments(PARSE_ARGV 2 CLI "" "TIMEOUT" "ARGS")
  add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${CLI_ARGS}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  if(CLI_TIMEOUT)
    set_tests_properties(${name} PROPERTIES TIMEOUT ${CLI_TIMEOUT})
  endif()
endfunction()

# The command lines' handling of bad input (exit 2, nothing written) and their exit statuses.
subgrade_cli_test(cli.bad_input cli_test.sh ARGS $<TARGET_FILE:soft-contact> $<TARGET_FILE:plate-load> $<TARGET_FILE:make-packing> $<TARGET_FILE:render-figures> $<TARGET_FILE:fit-foundation>)
# Crash safety: SIGKILL at random moments (fixed seed) and --resume give the uninterrupted outputs;
# damaged checkpoints fall back to the previous one; SIGINT/SIGTERM stop with a resumable checkpoint.
subgrade_cli_test(cli.kill_and_resume kill_resume_test.sh TIMEOUT 900 ARGS $<TARGET_FILE:plate-load> 10)
# Input fuzzing (fixed seed, fixed case count): exit 0, 2 or 3 only, nothing written on 2.
subgrade_cli_test(cli.fuzz_inputs fuzz_inputs_test.sh TIMEOUT 900 ARGS $<TARGET_FILE:plate-load> $<TARGET_FILE:make-packing> ${PROJECT_SOURCE_DIR})
# Parameter studies: a 6-row table through GNU parallel (2 jobs x 1 thread), killed with -9 and
# completed by the same command; specimens deposited once; bad tables exit 2 with one line.
subgrade_cli_test(cli.sweep sweep_test.sh TIMEOUT 600 ARGS $<TARGET_FILE:plate-load>)
# The same table as a Slurm job array on a one-node Slurm the test starts on localhost (munged,
# slurmctld, slurmd as root, stopped afterwards): its sweep.csv equals GNU parallel's but wall_s.
subgrade_cli_test(cli.slurm_sweep slurm_sweep_test.sh TIMEOUT 900 ARGS $<TARGET_FILE:plate-load>)
# Specimens as files: export (specimen.txt), import (--specimen FILE, particles.packing) at another
# time step, --scenario none, and the refusals of bad packings.
subgrade_cli_test(cli.specimen specimen_test.sh ARGS $<TARGET_FILE:plate-load>)
# docs/config-reference.md equals plate-load --config-reference (generated from the bindings table).
subgrade_cli_test(cli.config_reference config_reference_test.sh ARGS $<TARGET_FILE:plate-load> ${PROJECT_SOURCE_DIR})
# The cyclic protocol end to end (tiny, 2 short cycles): bad schedules exit 2, the load follows
# the schedule, a run stopped mid-pulse and resumed equals an uninterrupted one.
subgrade_cli_test(cli.cyclic cyclic_test.sh TIMEOUT 300 ARGS $<TARGET_FILE:plate-load>)
# soft-contact --rotational: bad input (exit 2, nothing written), the CSV's header and rows, the
# figure and --no-render.
subgrade_cli_test(cli.rotational_soft_contact rotational_soft_contact_cli_test.sh ARGS $<TARGET_FILE:soft-contact>)
# foundation.model = "kelvin_chain": N = 1 equals Burgers byte for byte, N = 3 resumes bitwise,
# bad chain inputs exit 2.
subgrade_cli_test(cli.kelvin_chain kelvin_chain_test.sh TIMEOUT 300 ARGS $<TARGET_FILE:plate-load>)
# fit-foundation: fit.png (a 1600 x 1200 PNG), the kelvin_chain fragment, --load-history.
subgrade_cli_test(cli.fit_foundation fit_foundation_test.sh ARGS $<TARGET_FILE:fit-foundation> $<TARGET_FILE:plate-load>)
# The OpenMP wait policy: plate-load sets GOMP_SPINCOUNT=1000 for itself unless the environment
# chose a policy; the policy changes no result.
subgrade_cli_test(cli.openmp_wait openmp_wait_test.sh ARGS $<TARGET_FILE:plate-load> ${PROJECT_SOURCE_DIR})
