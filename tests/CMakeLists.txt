include(GoogleTest)

# The test executables (suites, benchmarks) go to build/tests/bin, away from the applications'
# build/bin that etc/bashrc puts on PATH: a user typing `coreTests -help` should not run a suite.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests/bin)
# A build folder made before they moved holds them in build/bin too: removed, so that they leave PATH.
file(GLOB staleTestExecutables ${PROJECT_BINARY_DIR}/bin/*Tests ${PROJECT_BINARY_DIR}/bin/randomFieldsBenchmark)
if(staleTestExecutables)
  file(REMOVE ${staleTestExecutables})
endif()

# Where data that the project may not ship lies (real PEER records, ...). Tests that need it skip
# with a message when it is absent, so that a user's clone still passes.
set(PERISLIDE_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "Folder with shared test data (optional)")

# The single-node Slurm cluster of the ctest fixture slurmCluster (tests/support/slurm): its folder,
# and the file in which it writes SLURM_CONF=... once it is up.
set(PERISLIDE_SLURM_DIR "${PROJECT_BINARY_DIR}/slurmCluster")
set(PERISLIDE_SLURM_ENV "${PERISLIDE_SLURM_DIR}/slurm.env")

# Where the runs of the tutorial tests log the dictionary keys the code reads
# (PERISLIDE_DICTIONARY_KEYS, core/Dictionary), for tests/dictionaryKeys.
set(PERISLIDE_KEY_LOG_DIR "${PROJECT_BINARY_DIR}/tests/dictionaryKeys/logs")

# The time limits of the tests are scaled by PERISLIDE_TEST_TIMEOUT_FACTOR: the sanitizer build
# (bin/tools/sanitizerTests) runs the time loops 3 to 16 times slower. periSlide_timeout(var N)
# sets var to N seconds times the factor.
set(PERISLIDE_TEST_TIMEOUT_FACTOR 1 CACHE STRING "Multiplies the time limit of every test (a whole number)")
if(NOT PERISLIDE_TEST_TIMEOUT_FACTOR MATCHES "^[1-9][0-9]*$")
  message(FATAL_ERROR "PERISLIDE_TEST_TIMEOUT_FACTOR is '${PERISLIDE_TEST_TIMEOUT_FACTOR}': a whole number of 1 or more")
endif()
function(periSlide_timeout var seconds)
  math(EXPR scaled "${seconds} * ${PERISLIDE_TEST_TIMEOUT_FACTOR}")
  set(${var} ${scaled} PARENT_SCOPE)
endfunction()

# One executable per folder tests/<name>/ (all its *.cpp), linking the libraries it names.
function(periSlide_add_test_suite name)
  cmake_parse_arguments(ARG "" "" "DEPENDS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  if(NOT sources)
    message(STATUS "tests/${name}: no test sources yet, suite skipped")
    return()
  endif()
  add_executable(${name}Tests ${sources})
  target_link_libraries(${name}Tests PRIVATE ${ARG_DEPENDS} testSupport GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name}Tests PRIVATE
    PERISLIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PERISLIDE_BINARY_DIR="${PROJECT_BINARY_DIR}"
    PERISLIDE_SHARED_DIR="${PERISLIDE_SHARED_DIR}")
  gtest_discover_tests(${name}Tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 120)
endfunction()

add_subdirectory(support)

file(GLOB children RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(child ${children})
  get_filename_component(dir ${child} DIRECTORY)
  if(NOT dir STREQUAL "support" AND NOT dir STREQUAL "fuzz") # fuzz: added by the top level
    add_subdirectory(${dir})
  endif()
endforeach()
