periSlide_add_library(core DEPENDS Eigen3::Eigen OpenMP::OpenMP_CXX)
target_compile_definitions(core PRIVATE PERISLIDE_VERSION="${PERISLIDE_VERSION_STRING}")
