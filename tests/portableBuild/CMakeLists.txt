# The physics libraries and their tests built for another CPU target than the host's and run
# (tests/portableBuild/portableBuild.sh): the code paths a cluster build takes.
periSlide_timeout(timeout1500 1500)
add_test(NAME portableBuild_physicsSuites
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/portableBuild.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/build ${CMAKE_CXX_COMPILER})
set_tests_properties(portableBuild_physicsSuites PROPERTIES TIMEOUT ${timeout1500} LABELS portable)
