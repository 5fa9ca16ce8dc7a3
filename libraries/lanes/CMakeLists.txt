# The lane toolkit: SIMD vectors of doubles (GCC vector extensions) for the vectorised kernels,
# header only. Depends on nothing; the fast kernels (constitutive's batch returns, peridynamics'
# kernels/) depend on it, no physics does.
add_library(lanes INTERFACE)
target_include_directories(lanes INTERFACE ${PROJECT_SOURCE_DIR}/libraries)
