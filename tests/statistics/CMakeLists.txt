periSlide_add_test_suite(statistics DEPENDS statistics core)
# The t quantiles of the reference interval come from GSL, not from the code under test.
target_link_libraries(statisticsTests PRIVATE GSL::gsl)
