// The body map's yaw offset: read from the file, and removed from a pose by
// turning the body about its own z axis (hand-worked quaternions).
#include <gtest/gtest.h>

#include <cmath>

#include "prismbot/common/pose2d.h"
#include "prismbot/mocap/body_map.h"
#include "test_files.h"

using namespace prismbot;

TEST(BodyMap, ReadsAYawOffsetAndDefaultsItToZero) {
  const std::string file = test_files::write("bodies.yaml",
                                             "bodies:\n"
                                             "  - {name: a, robot: r1, yaw_offset: 0.3}\n"
                                             "  - {name: b, robot: r2}\n");
  const mocap::BodyMap map = mocap::BodyMap::loadFile(file);
  EXPECT_DOUBLE_EQ(map.entries()[0].yaw_offset, 0.3);
  EXPECT_DOUBLE_EQ(map.entries()[1].yaw_offset, 0.0);
  const std::string bad =
      test_files::yamlErrorOf("bad.yaml", "bodies:\n  - {name: a, robot: r1, yaw_offset: 7}\n",
                              [](const std::string& f) { mocap::BodyMap::loadFile(f); });
  EXPECT_NE(bad.find("yaw_offset"), std::string::npos) << bad;
}

TEST(BodyMap, RemovingTheOffsetTurnsTheHeadingAndKeepsTheTilt) {
  mocap::BodyPose p;
  // Yaw 0.5 rad about z.
  p.orientation = {{0, 0, std::sin(0.25), std::cos(0.25)}};
  mocap::removeYawOffset(p, 0.3);
  EXPECT_NEAR(
      yawFromQuaternion(p.orientation[0], p.orientation[1], p.orientation[2], p.orientation[3]),
      0.2, 1e-12);
  // A body tilted 0.1 rad about its own x axis, then yawed 1.0: the offset
  // turns it about its own z, so the tilt stays a roll of 0.1 about the new x.
  // q = qz(1.0) * qx(0.1); expected qz(1.0) * qx(0.1) * qz(-0.4).
  auto mul = [](const std::array<double, 4>& a, const std::array<double, 4>& b) {
    return std::array<double, 4>{{a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
                                  a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
                                  a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
                                  a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2]}};
  };
  const std::array<double, 4> qz{{0, 0, std::sin(0.5), std::cos(0.5)}};
  const std::array<double, 4> qx{{std::sin(0.05), 0, 0, std::cos(0.05)}};
  const std::array<double, 4> back{{0, 0, std::sin(-0.2), std::cos(-0.2)}};
  p.orientation = mul(qz, qx);
  mocap::removeYawOffset(p, 0.4);
  const std::array<double, 4> expected = mul(mul(qz, qx), back);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(p.orientation[i], expected[i], 1e-12) << i;
}
