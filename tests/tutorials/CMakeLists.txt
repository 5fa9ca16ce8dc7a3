# Case-level tests: every tutorial runs its Allrun in a copy under the build tree, with the
# applications of this build on PATH; and applications fail cleanly on bad input.
periSlide_timeout(timeout900 900)
set(runner ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial.sh)
# TUTORIAL[:END_TIME]: a tutorial whose full run takes minutes is cut at END_TIME seconds of
# simulated time (every stage and every utility of its Allrun still runs).
foreach(entry landslide/seismicSlope:4 landslide/slope3D:3.5 validation/gravitySlope:1.5 validation/sandColumnCollapse:0.04)
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 tutorial)
  set(endTime "")
  list(LENGTH parts nParts)
  if(nParts GREATER 1)
    list(GET parts 1 endTime)
  endif()
  string(REPLACE "/" "_" testName ${tutorial})
  add_test(NAME tutorial_${testName}
           COMMAND ${runner} ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${tutorial} ${CMAKE_CURRENT_BINARY_DIR}/runs ${endTime})
  set_tests_properties(tutorial_${testName} PROPERTIES TIMEOUT ${timeout900} LABELS tutorial)
endforeach()

# The study tutorials (tutorials/studies/*, and validation/newmarkSlope, a study of its own slope) with
# PERISLIDE_STUDY_SIZE members per group, every member cut at END_TIME s: TUTORIAL:END_TIME:SIZE:MEMBERS.
foreach(entry studies/monteCarloCohesion:1.2:2:4 studies/groundMotionTypes:1.2:2:4 studies/coupledUncertainty:1.2:2:8
              studies/pgaSweep:1.2:0:4 studies/particleConvergence:1.2:0:5 studies/baseConditions:1.2:0:8 studies/bondFailure:1.2:0:6
              studies/softeningConvergence:1.2:0:8
              validation/newmarkSlope:1.2:0:6)
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 tutorial)
  list(GET parts 1 endTime)
  list(GET parts 2 size)
  list(GET parts 3 members)
  if(size EQUAL 0)
    set(size "")
  endif()
  string(REPLACE "/" "_" testName ${tutorial})
  add_test(NAME tutorial_${testName}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runStudyTutorial.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${tutorial}
                   ${CMAKE_CURRENT_BINARY_DIR}/runs ${endTime} "${size}" ${members})
  set_tests_properties(tutorial_${testName} PROPERTIES TIMEOUT ${timeout900} LABELS tutorial)
endforeach()
# The pulse-like against non-pulse study on the real PEER records of ../shared (skipped without them).
add_test(NAME tutorial_studies_groundMotionTypes_realRecords
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runStudyTutorial.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} studies/groundMotionTypes
                 ${CMAKE_CURRENT_BINARY_DIR}/runs 1.2 "" 10 ${PERISLIDE_SHARED_DIR}/data/ground-motions)
set_tests_properties(tutorial_studies_groundMotionTypes_realRecords PROPERTIES TIMEOUT ${timeout900} LABELS tutorial SKIP_RETURN_CODE 77)

# The runs of the tutorials log every dictionary key the code reads; tests/dictionaryKeys compares
# them with the documented keys once all have run (fixture dictionaryKeyLogs).
get_property(tutorialTests DIRECTORY PROPERTY TESTS)
list(FILTER tutorialTests INCLUDE REGEX "^tutorial_")
list(REMOVE_ITEM tutorialTests tutorial_studies_groundMotionTypes_realRecords)
set_tests_properties(${tutorialTests} PROPERTIES ENVIRONMENT "PERISLIDE_DICTIONARY_KEYS=${PERISLIDE_KEY_LOG_DIR}"
                     FIXTURES_REQUIRED dictionaryKeyLogFolder FIXTURES_SETUP dictionaryKeyLogs)

add_test(NAME blockParticles_reportsTyposWithFileAndLine
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/badInput.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/runs)

add_test(NAME pdToVTK_missingCaseIsAnError COMMAND pdToVTK -case ${CMAKE_CURRENT_BINARY_DIR}/noSuchCase)
set_tests_properties(pdToVTK_missingCaseIsAnError PROPERTIES WILL_FAIL TRUE)
