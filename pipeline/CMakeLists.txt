# Config, stage runner, the chain, dumps, the CLI.
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(SQLite3 REQUIRED)  # the watcher's job journal (journal.cpp)
file(GLOB PIPELINE_SOURCES CONFIGURE_DEPENDS src/*.cpp src/stages/*.cpp)
list(REMOVE_ITEM PIPELINE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)
# report.html's script and style sheet, compiled in as they are: report_assets() (report_parts.hpp).
include(${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake)
set(REPORT_ASSETS_CPP ${CMAKE_CURRENT_BINARY_DIR}/report_assets_data.cpp)
solepath_embed_files(OUTPUT ${REPORT_ASSETS_CPP} NAMESPACE solepath::pipeline::report
  FUNCTION report_assets FILES ${CMAKE_CURRENT_SOURCE_DIR}/assets/report.js
  ${CMAKE_CURRENT_SOURCE_DIR}/assets/report.css)
add_library(solepath_pipeline STATIC ${PIPELINE_SOURCES} ${REPORT_ASSETS_CPP})
add_library(solepath::pipeline ALIAS solepath_pipeline)
target_include_directories(solepath_pipeline PUBLIC include)
target_link_libraries(solepath_pipeline PUBLIC solepath::io solepath::geometry solepath::kinematics
  PRIVATE CLI11::CLI11 yaml-cpp nlohmann_json::nlohmann_json Threads::Threads SQLite::SQLite3
  solepath_warnings)
target_compile_definitions(solepath_pipeline PRIVATE SOLEPATH_VERSION="${PROJECT_VERSION}")

add_executable(solepath src/main.cpp)
target_link_libraries(solepath PRIVATE solepath::pipeline solepath_warnings)
set_target_properties(solepath PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
