periSlide_add_test_suite(core DEPENDS core OpenMP::OpenMP_CXX)
