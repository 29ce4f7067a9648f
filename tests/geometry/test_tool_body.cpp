// The gun body's wire cage against a flat top, where when it cuts is known in closed form.
#include "geometry/shapes.hpp"
#include "solepath/geometry/tool_body.hpp"
#include "test_common.hpp"

#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace solepath::geometry {
namespace {

// A TCP on the flat top (z = 12) of a wide prism, the body tilted by theta from the top's normal:
// its end next to the nozzle, a disc of radius r at `near` behind the TCP, dips lowest by
// r sin(theta) below its centre, which stands near cos(theta) above the top. So the body first
// meets the top at tan(theta) = near / r; the rest of it lies farther up.
TEST(ToolBody, CutsAFlatTopExactlyWhereTheTiltedEndDipsIntoIt) {
  constexpr double height = 12, r = 15, near = 10, far = 160;
  RayCaster caster(std::make_shared<const TriMesh>(test::disk_prism(400, height, 64)));
  const Eigen::Vector3d tcp(0, 0, height);
  const double critical = std::atan(near / r);
  for (const double azimuth : {0.0, 0.7, 2.0, 4.0}) {  // which way the body leans, round z
    const Eigen::Vector3d lean_to(std::cos(azimuth), std::sin(azimuth), 0);
    for (const double delta : {-0.02, 0.02}) {  // rad either side of the critical tilt
      const double theta = critical + delta;
      const Eigen::Vector3d axis = std::cos(theta) * Eigen::Vector3d::UnitZ() + std::sin(theta) * lean_to;
      int rays = 0;
      const double depth = body_cut(caster, tcp, axis, axis.unitOrthogonal(), {r, near, far}, false, &rays);
      EXPECT_GT(rays, 2 * 12) << "the cage casts its lines and rings";
      if (delta < 0) {
        EXPECT_EQ(depth, -1) << "azimuth " << azimuth << ", tilt " << theta;
      } else {
        // The cage finds the cut at the end next to the nozzle: `near` behind the TCP along the
        // axis (the end face), or a little more (a line along the side, just past the end).
        EXPECT_GE(depth, near - 1e-9) << "azimuth " << azimuth << ", tilt " << theta;
        EXPECT_LE(depth, near + 1.0) << "azimuth " << azimuth << ", tilt " << theta;
        EXPECT_GE(body_cut(caster, tcp, axis, axis.unitOrthogonal(), {r, near, far}, true), 0)
            << "first_only sees the same cut";
      }
    }
  }
  // Square to the top with the end resting 0.05 mm above it: clear.
  EXPECT_EQ(body_cut(caster, tcp, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), {r, 0.05, far}, false), -1);
}

// A cylinder of the body off the tool axis (an angled gun's rear part), given in the TCP frame:
// with the tool square to the top (TCP z pointing down into it) a horizontal cylinder whose axis
// runs `a` above the top meets it exactly when its radius exceeds a, whatever the spin about the
// tool axis; gun_body puts the shorthand's cylinder first, then the further ones as given.
TEST(ToolBody, ACylinderOffTheToolAxisIsPlacedWithThePosesWholeFrame) {
  constexpr double height = 12, a = 20;
  RayCaster caster(std::make_shared<const TriMesh>(test::disk_prism(400, height, 64)));
  for (const double spin : {0.0, 1.1, 2.5}) {
    Eigen::Isometry3d T_mesh_tcp = Eigen::Isometry3d::Identity();
    T_mesh_tcp.linear() = (Eigen::AngleAxisd(spin, Eigen::Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()))
                              .toRotationMatrix();
    T_mesh_tcp.translation() = Eigen::Vector3d(0, 0, height);
    for (const double radius : {a - 0.5, a + 0.5}) {
      const GunCylinder side{Eigen::Vector3d(0, 0, -a), Eigen::Vector3d(60, 0, -a), radius};
      const double depth = body_cut(caster, T_mesh_tcp, side, kContactToleranceMm, false);
      if (radius < a) {
        EXPECT_EQ(depth, -1) << "spin " << spin;
      } else {
        EXPECT_GE(depth, 0) << "spin " << spin;
        EXPECT_LE(depth, 0.5 + 1e-9) << "the cut is at the top, a - r below the cylinder's axis";
      }
    }
    // The same cylinder tilted up away from the top by its own radius never reaches it.
    const GunCylinder raised{Eigen::Vector3d(0, 0, -a), Eigen::Vector3d(60, 0, -a - 40), a - 1};
    EXPECT_EQ(body_cut(caster, T_mesh_tcp, raised, 0, false), -1) << "spin " << spin;
  }
  const std::vector<GunCylinder> body = gun_body(15, 80, 10, {0, 0, -90, 70, 0, -160, 20});
  ASSERT_EQ(body.size(), 2u);
  EXPECT_EQ(body[0].from_mm, Eigen::Vector3d(0, 0, -10));
  EXPECT_EQ(body[0].to_mm, Eigen::Vector3d(0, 0, -90));
  EXPECT_EQ(body[1].to_mm, Eigen::Vector3d(70, 0, -160));
  EXPECT_EQ(body[1].radius_mm, 20);
  EXPECT_TRUE(gun_body(0, 80, 10, {}).empty()) << "radius 0: no first cylinder";
  EXPECT_THROW(gun_body(15, 80, 10, {1, 2, 3}), std::invalid_argument);
  EXPECT_THROW(gun_body(15, 80, 10, {0, 0, -90, 0, 0, -90, 20}), std::invalid_argument);
}

}  // namespace
}  // namespace solepath::geometry
