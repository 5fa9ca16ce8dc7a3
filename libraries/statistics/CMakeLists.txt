periSlide_add_library(statistics DEPENDS core)
# No fused multiply-adds: the quantiles and the bootstrap interval are then the same bit for bit
# on CPUs with and without FMA (and equal to an independent computation in double precision).
target_compile_options(statistics PRIVATE -ffp-contract=off)
