# Case-level tests: every tutorial runs its Allrun in a copy under the build tree, with the
# applications of this build on PATH; and applications fail cleanly on bad input.
set(runner ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial.sh)
# TUTORIAL[:END_TIME]: a tutorial whose full run takes minutes is cut at END_TIME seconds of
# simulated time (every stage and every utility of its Allrun still runs).
foreach(entry landslide/seismicSlope:4 validation/gravitySlope:1.5 validation/sandColumnCollapse:0.04)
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
  set_tests_properties(tutorial_${testName} PROPERTIES TIMEOUT 900 LABELS tutorial)
endforeach()

# The study tutorials (landslide/pgaSweep, landslide/particleConvergence) run with every sub-case
# cut at END_TIME seconds; tests/tutorials/runStudy.sh checks their table, since a study case has
# none of the particles and VTK files that runTutorial.sh looks for in a case.
foreach(entry landslide/pgaSweep:1 landslide/particleConvergence:1)
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 tutorial)
  list(GET parts 1 endTime)
  string(REPLACE "/" "_" testName ${tutorial})
  add_test(NAME tutorial_${testName}
           COMMAND ${PROJECT_SOURCE_DIR}/tests/tutorials/runStudy.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${tutorial}
                   ${CMAKE_CURRENT_BINARY_DIR}/runs ${endTime})
  set_tests_properties(tutorial_${testName} PROPERTIES TIMEOUT 900 LABELS tutorial)
endforeach()

add_test(NAME blockParticles_reportsTyposWithFileAndLine
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/badInput.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/runs)

# Every application answers -help with its options, one line each.
foreach(app blockParticles renumberParticles pdToVTK pdFoam computeRunout surfaceProfile tabulateRunout pdDictionary)
  add_test(NAME ${app}_help COMMAND ${app} -help)
  set_tests_properties(${app}_help PROPERTIES PASS_REGULAR_EXPRESSION "-case DIR +the case folder")
endforeach()
add_test(NAME pdToVTK_missingCaseIsAnError COMMAND pdToVTK -case ${CMAKE_CURRENT_BINARY_DIR}/noSuchCase)
set_tests_properties(pdToVTK_missingCaseIsAnError PROPERTIES WILL_FAIL TRUE)
