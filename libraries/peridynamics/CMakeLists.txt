periSlide_add_library(peridynamics DEPENDS core particles constitutive Eigen3::Eigen OpenMP::OpenMP_CXX)
