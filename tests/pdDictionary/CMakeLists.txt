periSlide_add_test_suite(pdDictionary DEPENDS core)
add_dependencies(pdDictionaryTests pdDictionary)

# etc/RunFunctions' setEntry, sourced by sh: it edits through pdDictionary, and a failure returns 1
# (the file unchanged) instead of ending the shell that sourced it.
add_test(NAME setEntry_shellFunction
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/setEntry.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/setEntry)
