periSlide_add_library(limitEquilibrium DEPENDS particles core Eigen3::Eigen)
