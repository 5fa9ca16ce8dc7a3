periSlide_timeout(timeout600 600)
periSlide_timeout(timeout900 900)
periSlide_add_test_suite(studies DEPENDS studies groundMotion statistics core)

# Whole studies of the seismic slope (members cut short in simulated time), run as users run them:
# the same members give the same bits with 1 and 2 local workers and under MPI with 2 ranks; a
# kill -9 of the runner, then the same command, gives the same final table; a real single-node
# Slurm runs them as a job array.
set(studyScripts ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME Study_sameBitsWithOneAndTwoWorkersAndMpi
         COMMAND ${studyScripts}/runnersGiveTheSameBits.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/runs)
add_test(NAME Study_killedRunnerResumesToTheSameTable
         COMMAND ${studyScripts}/killAndResume.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/runs)
set_tests_properties(Study_sameBitsWithOneAndTwoWorkersAndMpi Study_killedRunnerResumesToTheSameTable
                     PROPERTIES TIMEOUT ${timeout900} LABELS study RESOURCE_LOCK cores)

add_test(NAME Slurm_studyRunsAsAJobArray
         COMMAND ${studyScripts}/slurmJobArray.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/runs
                 ${PERISLIDE_SLURM_ENV})
set_tests_properties(Slurm_studyRunsAsAJobArray PROPERTIES TIMEOUT ${timeout900} LABELS study FIXTURES_REQUIRED slurmCluster
                     SKIP_RETURN_CODE 77 RESOURCE_LOCK cores)

# strengthReduction on the gravity slope at dx = 1 m (5 trials), killed and resumed: judged trials
# are not run again, the summary's bracket agrees with the trials' verdicts.
add_test(NAME StrengthReduction_killedSearchResumesWithoutRerunningJudgedTrials
         COMMAND ${studyScripts}/strengthReductionKillAndResume.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/runs)
set_tests_properties(StrengthReduction_killedSearchResumesWithoutRerunningJudgedTrials PROPERTIES TIMEOUT ${timeout600} LABELS study)
