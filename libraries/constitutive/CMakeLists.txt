periSlide_add_library(constitutive DEPENDS core lanes Eigen3::Eigen)
# -ffp-contract=off: the batched updates (DruckerPrager, LinearElastic) promise elastic lanes
# bit-identical to the scalar integrate(), i.e. the same IEEE operations in the same order. GCC fuses
# a * b + c into an FMA by default in C++ even with -std=c++20 (only ISO C turns that off), and then
# whether two spellings of one formula round alike depends on how each was fused (with the vectorised
# batch code they did not).
# -Wno-psabi: without AVX-512 GCC notes that the 64-byte vectors of DruckerPrager's batched update
# (DruckerPragerBatch.cpp)
# would be passed differently by another ABI; they never cross a function boundary (inlined, internal).
target_compile_options(constitutive PRIVATE -fopenmp-simd -ffp-contract=off -Wno-psabi)
