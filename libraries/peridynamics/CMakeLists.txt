periSlide_add_library(peridynamics DEPENDS core parallel particles constitutive lanes Eigen3::Eigen OpenMP::OpenMP_CXX)
# The readable reference implementation and the fast kernels, in folders of their own.
file(GLOB peridynamicsParts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/reference/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/kernels/*.cpp)
target_sources(peridynamics PRIVATE ${peridynamicsParts})
