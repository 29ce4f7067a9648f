# Robot models, FK/IK, rotations, timing, tracking simulation. Eigen, TBB for the
# placement search's parallel loops (placement.cpp), FCL for the distances of the collision
# check (collision_fcl.cpp alone).
find_package(TBB REQUIRED)
find_package(fcl REQUIRED)
file(GLOB KINEMATICS_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(solepath_kinematics STATIC ${KINEMATICS_SOURCES})
add_library(solepath::kinematics ALIAS solepath_kinematics)
target_include_directories(solepath_kinematics PUBLIC include)
target_link_libraries(solepath_kinematics PUBLIC Eigen3::Eigen solepath::options PRIVATE TBB::tbb fcl solepath_warnings)

# The option field tables' facility (include/solepath/options/fields.hpp): header-only, in the
# bottom module's tree so that every module's options structs can declare their tables with it.
add_library(solepath_options INTERFACE)
add_library(solepath::options ALIAS solepath_options)
target_include_directories(solepath_options INTERFACE include)
