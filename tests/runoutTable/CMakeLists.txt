periSlide_add_test_suite(runoutTable DEPENDS postProcessing core)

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
