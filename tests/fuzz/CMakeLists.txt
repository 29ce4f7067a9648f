# libFuzzer targets (issue 10, Deliver 3; docs/safety.md "Fuzzing"). Off by default: they need
# clang, whose libFuzzer provides main(), and the libraries they call built with coverage
# instrumentation (-fsanitize=fuzzer-no-link) and the sanitizers. tests/fuzz/run.sh configures
# such a tree in build-fuzz/, builds the targets, makes the seed corpus and runs each target.
option(SOLEPATH_FUZZ "Build the libFuzzer targets in tests/fuzz/ (clang only)" OFF)
if(NOT SOLEPATH_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SOLEPATH_FUZZ=ON needs clang (libFuzzer); configure with CC=clang CXX=clang++")
endif()

function(solepath_fuzz_target name)
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} solepath_warnings)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endfunction()

solepath_fuzz_target(fuzz_config solepath::pipeline)
solepath_fuzz_target(fuzz_robot solepath::io)
solepath_fuzz_target(fuzz_native_readers solepath::io)
solepath_fuzz_target(fuzz_import solepath::io)
solepath_fuzz_target(fuzz_dump_readers solepath::io)
solepath_fuzz_target(fuzz_scan solepath::io)
