periSlide_add_test_suite(parallel DEPENDS parallel core OpenMP::OpenMP_CXX)
