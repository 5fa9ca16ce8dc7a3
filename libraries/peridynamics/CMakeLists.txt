periSlide_add_library(peridynamics DEPENDS core parallel particles constitutive Eigen3::Eigen OpenMP::OpenMP_CXX)
