# The lane toolkit: SIMD vectors of doubles (GCC vector extensions) for the vectorised kernels,
# header only. Depends on nothing; the fast kernels (constitutive's batch returns, peridynamics'
# kernels/) depend on it, no physics does.
add_library(lanes INTERFACE)
target_include_directories(lanes INTERFACE ${PROJECT_SOURCE_DIR}/libraries)
# Without AVX-512 (e.g. PERISLIDE_ARCH=x86-64-v3) GCC notes that the 64-byte lane vectors would be
# passed differently by another ABI; they never cross a non-inlined function boundary.
target_compile_options(lanes INTERFACE -Wno-psabi)
