periSlide_add_test_suite(badInput DEPENDS core)
# The suite runs the applications themselves on a small case.
add_dependencies(badInputTests blockParticles pdFoam setCohesionField renumberParticles pdToVTK computeRunout surfaceProfile
                 plotParticles slopeStability)
