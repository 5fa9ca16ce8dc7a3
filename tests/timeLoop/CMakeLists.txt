# An executable of its own: its tests replace the global operator new to count allocations.
periSlide_add_test_suite(timeLoop DEPENDS peridynamics constitutive particles core)
target_include_directories(timeLoopTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../peridynamics)
