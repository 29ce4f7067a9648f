find_package(GTest REQUIRED)
include(GoogleTest)

# Where tests find ../shared (the boot mesh, the seed paper). Tests fail, not skip, without it.
set(SOLEPATH_SHARED_DEFAULT ${PROJECT_SOURCE_DIR}/../shared)

# Scratch files of the tests (std::filesystem::temp_directory_path) go under the build tree, so
# two build trees running their suites at once (a sanitizer tree beside the Release one) do not
# share, and wipe, each other's folders.
set(SOLEPATH_TEST_TMP ${CMAKE_BINARY_DIR}/test-tmp)
file(MAKE_DIRECTORY ${SOLEPATH_TEST_TMP})

function(solepath_test_suite name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name}_tests ${sources})
  target_include_directories(${name}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name}_tests PRIVATE ${ARGN} GTest::gtest GTest::gtest_main
    solepath_warnings)
  target_compile_definitions(${name}_tests PRIVATE
    SOLEPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SOLEPATH_BINARY="$<TARGET_FILE:solepath>"
    SOLEPATH_SHARED_DEFAULT="${SOLEPATH_SHARED_DEFAULT}")
  gtest_discover_tests(${name}_tests DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "SOLEPATH_SOURCE_DIR=${PROJECT_SOURCE_DIR};TMPDIR=${SOLEPATH_TEST_TMP}")
endfunction()

solepath_test_suite(kinematics solepath::kinematics)
solepath_test_suite(geometry solepath::geometry)
solepath_test_suite(io solepath::io)
solepath_test_suite(pipeline solepath::pipeline)
solepath_test_suite(golden solepath::pipeline)

# The stage table's own tests (test_stage_table.cpp) reach the pipeline's private headers.
target_include_directories(pipeline_tests PRIVATE ${PROJECT_SOURCE_DIR}/pipeline/src)
