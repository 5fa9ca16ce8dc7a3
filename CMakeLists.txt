cmake_minimum_required(VERSION 3.20)
project(PeriSlide VERSION 0.1.0 LANGUAGES CXX)

# PeriSlide: earthquake-triggered landslides with non-ordinary state-based peridynamics.
# One project: shared libraries under libraries/, applications under applications/,
# GoogleTest suites under tests/ (run with ctest).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(BUILD_SHARED_LIBS ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Everything lands in build/bin and build/lib so that etc/bashrc can put one folder on PATH.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_BUILD_RPATH ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../lib")

option(PERISLIDE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(PERISLIDE_BUILD_BENCHMARKS "Build the benchmarks (Google Benchmark)" ON)
# libFuzzer targets of the input readers (tests/fuzz, doc/testing.md): Clang only. Everything is
# then compiled with coverage and AddressSanitizer + UndefinedBehaviorSanitizer, so build them in a
# folder of their own (tests/fuzz/runFuzzers.sh does).
option(PERISLIDE_FUZZ "Build the libFuzzer targets (Clang; instruments the whole build)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED) # header-only: Boost.CRC (libraries/studies/RecordChecksum)
find_package(GSL REQUIRED)
find_package(OpenMP REQUIRED)
find_package(MPI REQUIRED COMPONENTS CXX) # pdStudy run -parallel (libraries/studies/MpiRunner)
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)

# The time loop is written for the vector units of the CPU it runs on (AVX2, AVX-512 where there
# are: twice the bonds per pass of the pair-block products): by default the build targets the build
# host's CPU, as GROMACS and LAMMPS builds do. For cluster nodes that differ from the build host,
# name their architecture (-DPERISLIDE_ARCH=x86-64-v3, znver4, ...), or give an empty value for the
# compiler's generic target (portable, but without the wide vector units the kernels are written
# for: doc/performance.md).
set(PERISLIDE_ARCH "native" CACHE STRING "-march= of the build (native: the build host's CPU; empty: the compiler's generic target)")
if(PERISLIDE_ARCH)
  include(CheckCXXCompilerFlag)
  string(MAKE_C_IDENTIFIER "PERISLIDE_MARCH_${PERISLIDE_ARCH}" marchCheck)
  check_cxx_compiler_flag("-march=${PERISLIDE_ARCH}" ${marchCheck})
  if(${marchCheck})
    add_compile_options(-march=${PERISLIDE_ARCH})
    # GCC 12 warns falsely inside its own avx512fintrin.h when Eigen uses AVX-512 (GCC bug 105593).
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
      add_compile_options(-Wno-maybe-uninitialized)
    endif()
  else()
    message(WARNING "PERISLIDE_ARCH: the compiler does not take -march=${PERISLIDE_ARCH}; building for its generic target")
  endif()
endif()

# -Wrestrict: GCC 12 reports false positives on std::string concatenation (GCC bug 105329).
add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)
endif()

set(PERISLIDE_VERSION_STRING ${PROJECT_VERSION})

# Every library: libraries/<name>/*.cpp, headers included as "<name>/File.hpp".
function(periSlide_add_library name)
  cmake_parse_arguments(ARG "" "" "DEPENDS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  if(NOT sources)
    message(FATAL_ERROR "libraries/${name}: no .cpp files")
  endif()
  add_library(${name} SHARED ${sources})
  set_target_properties(${name} PROPERTIES OUTPUT_NAME periSlide_${name})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/libraries)
  target_link_libraries(${name} PUBLIC ${ARG_DEPENDS})
endfunction()

# Every application: one folder with <name>.cpp (plus helpers), linking the libraries it names.
function(periSlide_add_application name)
  cmake_parse_arguments(ARG "" "" "DEPENDS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS})
  # Listed for the tests that every application answers -help and is bash-completed.
  set_property(GLOBAL APPEND PROPERTY PERISLIDE_APPLICATIONS ${name})
  install(TARGETS ${name} RUNTIME DESTINATION bin)
endfunction()

# The layering of doc/layering.md: each library, application and test suite includes only the
# project libraries its CMakeLists.txt declares (also the ctest test `layering`, for edits made
# after the configure step).
execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayering.cmake
                RESULT_VARIABLE layeringResult OUTPUT_VARIABLE layeringOutput ERROR_VARIABLE layeringOutput)
if(NOT layeringResult EQUAL 0)
  message(FATAL_ERROR "${layeringOutput}")
endif()

if(PERISLIDE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PERISLIDE_FUZZ needs Clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(libraries)
add_subdirectory(applications)
if(PERISLIDE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(PERISLIDE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
