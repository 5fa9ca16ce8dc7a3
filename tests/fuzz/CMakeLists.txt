# libFuzzer targets of the input readers (-DPERISLIDE_FUZZ=ON, Clang only; see doc/testing.md and
# tests/fuzz/runFuzzers.sh). Added by the top level, not by tests/CMakeLists.txt.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz/bin)

function(periSlide_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "DEPENDS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzzers ${name})
endfunction()

add_custom_target(fuzzers)
periSlide_add_fuzzer(dictionaryFuzzer DEPENDS core)
periSlide_add_fuzzer(fieldFuzzer DEPENDS core)
periSlide_add_fuzzer(timeSeriesTableFuzzer DEPENDS core)
periSlide_add_fuzzer(recordFuzzer DEPENDS core groundMotion)
