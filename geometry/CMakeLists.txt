# Mesh and polyline types, sole frame, sections (CGAL), ray casting (Embree), rim, resampling,
# frames, procedural sample soles. CGAL stays in cgal_*.cpp, Embree in ray_caster.cpp; TBB runs
# frames' independent per-point ray tests in parallel.
find_package(CGAL REQUIRED)
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
file(GLOB GEOMETRY_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(solepath_geometry STATIC ${GEOMETRY_SOURCES})
add_library(solepath::geometry ALIAS solepath_geometry)
target_include_directories(solepath_geometry PUBLIC include)
target_link_libraries(solepath_geometry PUBLIC Eigen3::Eigen solepath::options
  PRIVATE CGAL::CGAL embree TBB::tbb solepath_warnings)
# GCC 12 reports false positives from inlined CGAL/Boost internals in this one file.
set_source_files_properties(src/cgal_ops.cpp PROPERTIES
  COMPILE_OPTIONS "-Wno-maybe-uninitialized;-Wno-restrict")
set_source_files_properties(src/cgal_union.cpp PROPERTIES
  COMPILE_OPTIONS "-Wno-maybe-uninitialized;-Wno-restrict")
