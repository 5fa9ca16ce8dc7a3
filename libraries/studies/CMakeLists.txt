periSlide_add_library(studies DEPENDS groundMotion statistics core)
target_link_libraries(studies PRIVATE MPI::MPI_CXX Boost::headers)
