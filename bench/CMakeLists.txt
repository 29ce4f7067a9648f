# Google Benchmark targets (configure with -DSOLEPATH_BUILD_BENCH=ON). Not part of the tests.
find_package(benchmark REQUIRED)

# The placement benchmarks run the chain's first stages on the samples: the pipeline, with its
# private stage table (pipeline/src).
add_executable(bench_kinematics bench_kinematics.cpp)
target_include_directories(bench_kinematics PRIVATE ${PROJECT_SOURCE_DIR}/pipeline/src)
target_link_libraries(bench_kinematics PRIVATE solepath::kinematics solepath::pipeline
  benchmark::benchmark solepath_warnings)
target_compile_definitions(bench_kinematics PRIVATE SOLEPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_trajectory bench_trajectory.cpp)
target_link_libraries(bench_trajectory PRIVATE solepath::kinematics benchmark::benchmark
  solepath_warnings)
target_compile_definitions(bench_trajectory PRIVATE SOLEPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Import of a 1M-triangle binary STL: the native reader against assimp (issue 3). Uses the io
# module's private reader header.
find_package(assimp REQUIRED)
add_executable(bench_import bench_import.cpp)
target_include_directories(bench_import PRIVATE ${PROJECT_SOURCE_DIR}/io/src)
target_link_libraries(bench_import PRIVATE solepath::io solepath::geometry assimp::assimp
  benchmark::benchmark solepath_warnings)

# The baseline of bench/run_scaling.sh: one assimp load with aiProcess_JoinIdenticalVertices.
add_executable(assimp_load assimp_load.cpp)
target_link_libraries(assimp_load PRIVATE assimp::assimp solepath_warnings)
