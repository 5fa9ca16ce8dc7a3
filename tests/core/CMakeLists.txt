periSlide_add_test_suite(core DEPENDS core OpenMP::OpenMP_CXX)
# The application test runs the built executable.
add_dependencies(coreTests pdListTimes)
