periSlide_add_library(parallel DEPENDS core OpenMP::OpenMP_CXX)
