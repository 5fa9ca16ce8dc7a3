add_library(testSupport STATIC TemporaryDirectory.cpp)
target_include_directories(testSupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(testSupport PUBLIC core)
target_compile_definitions(testSupport PRIVATE
  PERISLIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PERISLIDE_BINARY_DIR="${PROJECT_BINARY_DIR}"
  PERISLIDE_SHARED_DIR="${PERISLIDE_SHARED_DIR}")

add_subdirectory(slurm)
