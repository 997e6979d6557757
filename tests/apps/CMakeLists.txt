# The command lines' handling of bad input (exit 2, nothing written) and their exit statuses.
add_test(NAME cli.bad_input
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:soft-contact> $<TARGET_FILE:plate-load>
                 $<TARGET_FILE:make-packing> $<TARGET_FILE:render-figures> $<TARGET_FILE:fit-foundation>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# Crash safety: SIGKILL at random moments (fixed seed) and --resume give the uninterrupted outputs;
# damaged checkpoints fall back to the previous one; SIGINT/SIGTERM stop with a resumable checkpoint.
add_test(NAME cli.kill_and_resume
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume_test.sh $<TARGET_FILE:plate-load> 10
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.kill_and_resume PROPERTIES TIMEOUT 900)
# Input fuzzing (fixed seed, fixed case count): exit 0, 2 or 3 only, nothing written on 2.
add_test(NAME cli.fuzz_inputs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_inputs_test.sh $<TARGET_FILE:plate-load>
                 $<TARGET_FILE:make-packing> ${PROJECT_SOURCE_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.fuzz_inputs PROPERTIES TIMEOUT 900)
# Parameter studies: a 6-row table through GNU parallel (2 jobs x 1 thread), killed with -9 and
# completed by the same command; specimens deposited once; bad tables exit 2 with one line.
add_test(NAME cli.sweep
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_test.sh $<TARGET_FILE:plate-load>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.sweep PROPERTIES TIMEOUT 600)
# The same table as a Slurm job array on a one-node Slurm the test starts on localhost (munged,
# slurmctld, slurmd as root, stopped afterwards): its sweep.csv equals GNU parallel's but wall_s.
add_test(NAME cli.slurm_sweep
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep_test.sh $<TARGET_FILE:plate-load>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.slurm_sweep PROPERTIES TIMEOUT 900)
# Specimens as files: export (specimen.txt), import (--specimen FILE, particles.packing) at another
# time step, --scenario none, and the refusals of bad packings.
add_test(NAME cli.specimen
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/specimen_test.sh $<TARGET_FILE:plate-load>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# docs/config-reference.md equals plate-load --config-reference (generated from the bindings table).
add_test(NAME cli.config_reference
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/config_reference_test.sh $<TARGET_FILE:plate-load>
                 ${PROJECT_SOURCE_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# The cyclic protocol end to end (tiny, 2 short cycles): bad schedules exit 2, the load follows
# the schedule, a run stopped mid-pulse and resumed equals an uninterrupted one.
add_test(NAME cli.cyclic
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cyclic_test.sh $<TARGET_FILE:plate-load>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.cyclic PROPERTIES TIMEOUT 300)
# soft-contact --rotational: bad input (exit 2, nothing written), the CSV's header and rows, the
# figure and --no-render.
add_test(NAME cli.rotational_soft_contact
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rotational_soft_contact_cli_test.sh $<TARGET_FILE:soft-contact>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# foundation.model = "kelvin_chain": N = 1 equals Burgers byte for byte, N = 3 resumes bitwise,
# bad chain inputs exit 2.
add_test(NAME cli.kelvin_chain
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kelvin_chain_test.sh $<TARGET_FILE:plate-load>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.kelvin_chain PROPERTIES TIMEOUT 300)
# fit-foundation: fit.png (a 1600 x 1200 PNG), the kelvin_chain fragment, --load-history.
add_test(NAME cli.fit_foundation
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fit_foundation_test.sh $<TARGET_FILE:fit-foundation> $<TARGET_FILE:plate-load>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# The OpenMP wait policy: plate-load sets GOMP_SPINCOUNT=1000 for itself unless the environment
# chose a policy; the policy changes no result.
add_test(NAME cli.openmp_wait
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/openmp_wait_test.sh $<TARGET_FILE:plate-load>
                 ${PROJECT_SOURCE_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
