periSlide_add_test_suite(particles DEPENDS particles core)
# The application test runs the built executable.
add_dependencies(particlesTests renumberParticles)
