# A real single-node Slurm cluster (slurmctld, slurmd and munged of this machine) for the tests
# that need one: the ctest fixture slurmCluster. Its setup test Slurm_clusterStart runs
# startSlurm.sh on ${PERISLIDE_SLURM_DIR} (the folder <build>/slurmCluster: configuration, state,
# spool, logs) and, once the node is idle, writes the line SLURM_CONF=<that folder>/slurm.conf to
# ${PERISLIDE_SLURM_ENV} (<build>/slurmCluster/slurm.env); its cleanup test Slurm_clusterStop
# stops the daemons after the last test that needs them. A test using the cluster:
#
#   add_test(NAME Slurm_myTest COMMAND myTest.sh ${PERISLIDE_SLURM_ENV})
#   set_tests_properties(Slurm_myTest PROPERTIES FIXTURES_REQUIRED slurmCluster SKIP_RETURN_CODE 77)
#
# and in myTest.sh: `[ -f "$1" ] || exit 77; . "$1"; export SLURM_CONF`, then sbatch, squeue,
# sinfo (no sacct: there is no slurmdbd). A GoogleTest case finds the file at
# PERISLIDE_BINARY_DIR "/slurmCluster/slurm.env". The file is absent where the cluster is not up:
# ctest runs a fixture's tests also when its setup was skipped (77: not root, Slurm or munge not
# installed), so such a test must skip itself when the file is absent, as runsAJobArray.sh does.
# `ctest -R Slurm_myTest` brings the setup and cleanup tests in by itself. The cluster schedules
# the jobs of tests that run at once (ctest -j), so no RESOURCE_LOCK is needed.
periSlide_timeout(timeout120 120)
periSlide_timeout(timeout180 180)
add_test(NAME Slurm_clusterStart COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/startSlurm.sh ${PERISLIDE_SLURM_DIR})
set_tests_properties(Slurm_clusterStart PROPERTIES FIXTURES_SETUP slurmCluster SKIP_RETURN_CODE 77 TIMEOUT ${timeout120})
add_test(NAME Slurm_clusterStop COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stopSlurm.sh ${PERISLIDE_SLURM_DIR})
set_tests_properties(Slurm_clusterStop PROPERTIES FIXTURES_CLEANUP slurmCluster TIMEOUT ${timeout120})

add_test(NAME Slurm_harnessRunsAJobArray
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runsAJobArray.sh ${PERISLIDE_SLURM_ENV} ${CMAKE_CURRENT_BINARY_DIR}/jobArray)
set_tests_properties(Slurm_harnessRunsAJobArray PROPERTIES FIXTURES_REQUIRED slurmCluster SKIP_RETURN_CODE 77 TIMEOUT ${timeout180})
