// Camera rays, keyframe interpolation (C1 positions, slerp orientations, look-at), the sun frame.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "core/common/earth.h"
#include "core/common/math_constants.h"
#include "core/render/frame_renderer.h"
#include "core/scene/camera.h"
#include "core/scene/flight_path.h"

namespace skyrender {
namespace {

double deg(double r) { return r * 180.0 / kPi; }

// The renderer's float directions (PixelDirections) are PinholeCamera's to float precision, unit
// length, and the vectorised row of four gives the same bits as four single calls (so the ray-cast
// and shade passes agree on every pixel).
TEST(PixelDirections, MatchThePinholeCameraAndTheRowOfFourMatchesSingleCalls) {
  CameraPose pose;
  pose.forward = glm::normalize(glm::dvec3(0.3, 0.9, -0.2));
  pose.right = glm::normalize(glm::cross(pose.forward, glm::dvec3(0, 0, 1)));
  pose.up = glm::cross(pose.right, pose.forward);
  const PinholeCamera cam(pose, 40.0, 64, 36);
  const PixelDirections dirs(cam);
  double worst_rad = 0.0;
  for (int y = 0; y < 36; ++y)
    for (int x = 0; x < 64; ++x) {
      const glm::vec3 d = dirs(x, y);
      EXPECT_NEAR(glm::length(glm::dvec3(d)), 1.0, 1e-6);
      // The angle by atan2(|a x b|, a . b): acos of a dot product near 1 would turn the 1e-7 length
      // error of a float unit vector into 5e-4 rad.
      const glm::dvec3 a(d), b = cam.direction(x + 0.5, y + 0.5);
      worst_rad = std::max(worst_rad, std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
      if (x % 4 == 0) {
        float rx[4], ry[4], rz[4];
        dirs.row_of_4(x, y, rx, ry, rz);
        for (int k = 0; k < 4; ++k) {
          const glm::vec3 single = dirs(x + k, y);
          EXPECT_EQ(rx[k], single.x);
          EXPECT_EQ(ry[k], single.y);
          EXPECT_EQ(rz[k], single.z);
        }
      }
    }
  EXPECT_LT(worst_rad, 1e-6);  // float: ~1e-7 rad; a wrong pixel centre would be 1e-2
}

TEST(PinholeCamera, CentreRayIsForwardAndEdgesSpanTheFieldOfView) {
  const CameraPose pose = from_angles(earth::map_to_world(0, 0, 1000), 30.0, -5.0, 0.0);
  const PinholeCamera cam(pose, 40.0, 160, 90);
  const glm::dvec3 centre = cam.direction(80, 45);
  EXPECT_NEAR(glm::dot(centre, pose.forward), 1.0, 1e-12);
  // Top and bottom edges are +-20 degrees from forward, in the plane of forward and up.
  EXPECT_NEAR(deg(std::acos(glm::dot(cam.direction(80, 0), pose.forward))), 20.0, 1e-9);
  EXPECT_NEAR(deg(std::acos(glm::dot(cam.direction(80, 90), pose.forward))), 20.0, 1e-9);
  EXPECT_GT(glm::dot(cam.direction(80, 0), pose.up), 0.0);  // row 0 is the top
  // Horizontal half-angle: atan(tan(20 deg) * 16/9).
  EXPECT_NEAR(deg(std::acos(glm::dot(cam.direction(160, 45), pose.forward))), deg(std::atan(std::tan(20.0 * kPi / 180) * 160.0 / 90.0)), 1e-9);
  EXPECT_GT(glm::dot(cam.direction(160, 45), pose.right), 0.0);
}

TEST(CameraPose, AnglesGiveAnOrthonormalRightHandedBasis) {
  for (double h : {0.0, 45.0, 190.0}) {
    for (double p : {-89.0, 0.0, 30.0}) {
      for (double r : {0.0, 20.0}) {
        const CameraPose c = from_angles(earth::map_to_world(50e3, -20e3, 3000), h, p, r);
        EXPECT_NEAR(glm::length(c.forward), 1.0, 1e-12);
        EXPECT_NEAR(glm::length(c.right), 1.0, 1e-12);
        EXPECT_NEAR(glm::dot(c.forward, c.right), 0.0, 1e-12);
        EXPECT_NEAR(glm::dot(c.forward, c.up), 0.0, 1e-12);
        EXPECT_NEAR(glm::length(glm::cross(c.right, c.up) + c.forward), 0.0, 1e-12);
        const earth::LocalFrame f = earth::local_frame(c.position_world);
        EXPECT_NEAR(deg(std::asin(glm::dot(c.forward, f.up))), p, 1e-9);  // pitch above the local horizon
      }
    }
  }
  // Heading 90 looks east; a right-wing-down roll tilts the right vector below the horizon.
  const CameraPose e = from_angles(earth::map_to_world(0, 0, 100), 90.0, 0.0, 10.0);
  EXPECT_NEAR(e.forward.x, 1.0, 1e-12);
  EXPECT_NEAR(deg(std::asin(-e.right.z)), 10.0, 1e-9);
}

TEST(FlightPath, PassesThroughKeyframesAndIsC1) {
  FlightSettings f;
  f.keyframes = {{0.0, {0, 0, 1000}, {}, 0, 0, 0}, {1.0, {100, 50, 1100}, {}, 10, 0, 0}, {3.0, {400, 0, 900}, {}, 20, 0, 0},
                 {4.0, {500, -80, 1000}, {}, 30, 0, 0}};
  SunSettings s;
  s.keyframes = {{0.0, 45.0, 180.0}};
  const FlightPath path(f, s);
  for (const auto& k : f.keyframes) EXPECT_NEAR(glm::length(path.position_map_m(k.time_s) - k.position_m), 0.0, 1e-9);
  // The velocity is continuous across interior keyframes (one-sided difference quotients agree).
  for (double t : {1.0, 3.0}) {
    const double h = 1e-5;
    const glm::dvec3 left = (path.position_map_m(t) - path.position_map_m(t - h)) / h;
    const glm::dvec3 right = (path.position_map_m(t + h) - path.position_map_m(t)) / h;
    EXPECT_LT(glm::length(left - right), 1e-2 * glm::length(left)) << "t = " << t;
  }
  // Clamped outside the keyframe range.
  EXPECT_NEAR(glm::length(path.position_map_m(-1.0) - f.keyframes[0].position_m), 0.0, 1e-9);
}

TEST(FlightPath, SlerpsOrientationsAtConstantAngularSpeed) {
  FlightSettings f;
  f.keyframes = {{0.0, {0, 0, 1000}, {}, 0.0, 0, 0}, {2.0, {0, 0, 1000}, {}, 80.0, 0, 0}};
  SunSettings s;
  s.keyframes = {{0.0, 45.0, 180.0}};
  const FlightPath path(f, s);
  for (double t : {0.0, 0.5, 1.0, 1.5, 2.0}) {
    const CameraPose p = path.pose(t);
    const double heading = deg(std::atan2(p.forward.x, p.forward.y));
    EXPECT_NEAR(heading, 40.0 * t, 1e-6) << "t = " << t;
  }
}

TEST(FlightPath, LookAtKeyframesLookAtTheTarget) {
  FlightSettings f;
  f.keyframes = {{0.0, {0, 0, 2000}, glm::dvec3{10000, 0, 500}, 0, 0, 0}, {1.0, {100, 0, 2000}, glm::dvec3{10000, 0, 500}, 0, 0, 0}};
  SunSettings s;
  s.keyframes = {{0.0, 45.0, 180.0}};
  const FlightPath path(f, s);
  const CameraPose p = path.pose(0.5);
  const glm::dvec3 target = earth::map_to_world(10000, 0, 500);
  EXPECT_NEAR(glm::dot(p.forward, glm::normalize(target - p.position_world)), 1.0, 1e-12);
  EXPECT_NEAR(glm::dot(p.right, earth::up(p.position_world)), 0.0, 1e-12);  // no roll
}

TEST(FlightPath, SunInterpolatesTheShortWayInAzimuth) {
  FlightSettings f;
  f.keyframes = {{0.0, {0, 0, 1000}, {}, 0, 0, 0}};
  SunSettings s;
  s.keyframes = {{0.0, 80.0, 350.0}, {10.0, 90.0, 10.0}};
  const FlightPath path(f, s);
  EXPECT_NEAR(path.sun(5.0).zenith_deg, 85.0, 1e-12);
  EXPECT_NEAR(std::fmod(path.sun(5.0).azimuth_deg + 360.0, 360.0), 0.0, 1e-9);
  const glm::dvec3 east = SunDirection{90.0, 90.0}.world();
  EXPECT_NEAR(east.x, 1.0, 1e-12);
}

TEST(SunFrame, PutsTheSunAtAzimuthZeroAndItsZenithAtTheObserver) {
  const glm::dvec3 observer = earth::map_to_world(80e3, 30e3, 5000);
  const glm::dvec3 sun = SunDirection{70.0, 123.0}.world();
  const SunFrame f = make_sun_frame(observer, sun);
  const glm::dvec3 s = f.to_sun_frame(sun);
  EXPECT_NEAR(s.y, 0.0, 1e-12);
  EXPECT_GT(s.x, 0.0);
  EXPECT_NEAR(s.z, glm::dot(sun, earth::up(observer)), 1e-12);
  // The observer is 85 km from the terrain centre: the local zenith angle differs from 70 deg.
  EXPECT_GT(std::abs(deg(std::acos(s.z)) - 70.0), 0.1);
  EXPECT_NEAR(glm::length(glm::cross(f.x, f.y) - f.z), 0.0, 1e-12);
}

}  // namespace
}  // namespace skyrender
