# Every key of every input dictionary documented, and every documented key read by the code: the
# key tables of the applications' READMEs and doc/ against the keys the runs of the tutorial tests
# looked up (checkDictionaryKeys.sh; the logs are written by core/Dictionary).
periSlide_timeout(timeout600 600)
add_test(NAME dictionaryKeys_clearLogs
         COMMAND sh -c "rm -rf '${PERISLIDE_KEY_LOG_DIR}' && mkdir -p '${PERISLIDE_KEY_LOG_DIR}'")
set_tests_properties(dictionaryKeys_clearLogs PROPERTIES FIXTURES_SETUP dictionaryKeyLogFolder)

add_test(NAME dictionaryKeys_documentedAndRead
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkDictionaryKeys.sh ${PROJECT_SOURCE_DIR} ${PERISLIDE_KEY_LOG_DIR})
set_tests_properties(dictionaryKeys_documentedAndRead PROPERTIES FIXTURES_REQUIRED dictionaryKeyLogs)

# Small cases for the branches the tutorials do not take (keyVariants.sh), logged like them.
add_test(NAME dictionaryKeys_variants
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/keyVariants.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/variants)
set_tests_properties(dictionaryKeys_variants PROPERTIES ENVIRONMENT "PERISLIDE_DICTIONARY_KEYS=${PERISLIDE_KEY_LOG_DIR}"
                     FIXTURES_REQUIRED dictionaryKeyLogFolder FIXTURES_SETUP dictionaryKeyLogs TIMEOUT ${timeout600})
