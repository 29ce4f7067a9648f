# Files in and out: mesh readers (assimp, native), robot files (YAML), CSV/PLY/JSON writers,
# robot program writers, the report.
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)  # zip_check.cpp: 3MF archives are checked before assimp opens them
file(GLOB IO_SOURCES CONFIGURE_DEPENDS src/*.cpp)

# Robot presets are compiled in from kinematics/robots/*.yaml (the one source of truth), so the
# executable does not depend on where the source tree is: robot_preset_texts(), keyed by file stem.
include(${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake)
file(GLOB ROBOT_PRESET_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/kinematics/robots/*.yaml)
set(ROBOT_PRESETS_CPP ${CMAKE_CURRENT_BINARY_DIR}/robot_presets_data.cpp)
solepath_embed_files(OUTPUT ${ROBOT_PRESETS_CPP} NAMESPACE solepath::io::detail
  FUNCTION robot_preset_texts KEY_STEM FILES ${ROBOT_PRESET_FILES})

# Tool presets likewise, from kinematics/tools/*.yaml: tool_preset_texts().
file(GLOB TOOL_PRESET_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/kinematics/tools/*.yaml)
set(TOOL_PRESETS_CPP ${CMAKE_CURRENT_BINARY_DIR}/tool_presets_data.cpp)
solepath_embed_files(OUTPUT ${TOOL_PRESETS_CPP} NAMESPACE solepath::io::detail
  FUNCTION tool_preset_texts KEY_STEM FILES ${TOOL_PRESET_FILES})

add_library(solepath_io STATIC ${IO_SOURCES} ${ROBOT_PRESETS_CPP} ${TOOL_PRESETS_CPP})
add_library(solepath::io ALIAS solepath_io)
target_include_directories(solepath_io PUBLIC include)
target_link_libraries(solepath_io PUBLIC solepath::geometry solepath::kinematics
  PRIVATE assimp::assimp yaml-cpp nlohmann_json::nlohmann_json ZLIB::ZLIB solepath_warnings)
target_compile_definitions(solepath_io PRIVATE SOLEPATH_VERSION="${PROJECT_VERSION}")

# Scans: a separate shared library, loaded at run time (see scan/CMakeLists.txt). The path the
# build puts it at is compiled in as the fallback after "next to the executable".
add_subdirectory(scan)
target_compile_definitions(solepath_io PRIVATE
  SOLEPATH_SCAN_LIBRARY="$<TARGET_FILE:solepath_scan>")
target_link_libraries(solepath_io PRIVATE ${CMAKE_DL_LIBS})
# Building solepath_io (and so the executable) builds the scan library too.
add_dependencies(solepath_io solepath_scan)
