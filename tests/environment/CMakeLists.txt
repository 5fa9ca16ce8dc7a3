# The user's environment: every executable answers -help, etc/bashrc puts the applications and
# only them on PATH and leaves OMP_NUM_THREADS alone, bash completion knows every application,
# and bin/installDependencies installs what the build uses.

# Every application (periSlide_add_application lists them) answers -help with its options, one
# line each; so do the tools of bin/ (randomFieldsBenchmark: tests/randomFields/benchmark).
get_property(applications GLOBAL PROPERTY PERISLIDE_APPLICATIONS)
foreach(app ${applications})
  add_test(NAME ${app}_help COMMAND ${app} -help)
  set_tests_properties(${app}_help PROPERTIES PASS_REGULAR_EXPRESSION "-case DIR +the case folder")
endforeach()
foreach(tool pdCloneCase installDependencies)
  add_test(NAME ${tool}_help COMMAND ${PROJECT_SOURCE_DIR}/bin/${tool} -help)
  set_tests_properties(${tool}_help PROPERTIES PASS_REGULAR_EXPRESSION "-help +print this usage and exit")
endforeach()

add_test(NAME environment_bashrc
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bashrc.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} "${applications}")
add_test(NAME environment_dependencies
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dependencies.sh ${PROJECT_SOURCE_DIR})
