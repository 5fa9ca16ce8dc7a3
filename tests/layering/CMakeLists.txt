# The layering of doc/layering.md: every include of a library, application or suite declared in
# its CMakeLists.txt (cmake/CheckLayering.cmake; the configure step runs it too).
add_test(NAME layering COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayering.cmake)
