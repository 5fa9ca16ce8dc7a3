periSlide_add_test_suite(postProcessing DEPENDS postProcessing particles core)
# The test reads the files back with VTK's own XML reader.
target_link_libraries(postProcessingTests PRIVATE ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS postProcessingTests MODULES ${VTK_LIBRARIES})
# The -time tests and PartialTimeDirectoryTest run the readers of results on a case.
add_dependencies(postProcessingTests pdToVTK computeRunout surfaceProfile plotParticles)
