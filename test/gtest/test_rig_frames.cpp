// The simulated rig's messages to its Motive (mocap/rig_frames.h), against
// datagrams written out by hand from the format.
#include <gtest/gtest.h>

#include "prismbot/mocap/rig_frames.h"

namespace prismbot {
namespace mocap {
namespace {

TEST(RigFrames, AFrameHoldsItsAgeAndEveryBodyListed) {
  const RigMessage m = parseRigMessage("frame 0.008 0 0.1 -0.2 1.5 2 0.3 0.4 -0.5");
  ASSERT_EQ(m.kind, RigMessage::Kind::Frame);
  EXPECT_DOUBLE_EQ(m.age, 0.008);
  ASSERT_EQ(m.poses.size(), 2u);
  EXPECT_EQ(m.poses[0].body, 0u);
  EXPECT_DOUBLE_EQ(m.poses[0].x, 0.1);
  EXPECT_DOUBLE_EQ(m.poses[0].y, -0.2);
  EXPECT_DOUBLE_EQ(m.poses[0].yaw, 1.5);
  EXPECT_EQ(m.poses[1].body, 2u);
  EXPECT_DOUBLE_EQ(m.poses[1].yaw, -0.5);
}

TEST(RigFrames, AFrameOfNoBodyIsAFrame) {
  const RigMessage m = parseRigMessage("frame 0.010");
  EXPECT_EQ(m.kind, RigMessage::Kind::Frame);
  EXPECT_TRUE(m.poses.empty());
}

TEST(RigFrames, TheFormattedFrameIsTheFormatsText) {
  EXPECT_EQ(formatRigFrame(0.008, {{0, 0.1, -0.2, 1.5}, {2, 0.3, 0.4, -0.5}}),
            "frame 0.008000 0 0.100000 -0.200000 1.500000 2 0.300000 0.400000 -0.500000");
}

TEST(RigFrames, AnOcclusionNamesItsBody) {
  const RigMessage on = parseRigMessage("occlude 3 1"), off = parseRigMessage("occlude 3 0");
  ASSERT_EQ(on.kind, RigMessage::Kind::Occlude);
  EXPECT_EQ(on.body, 3u);
  EXPECT_TRUE(on.occluded);
  ASSERT_EQ(off.kind, RigMessage::Kind::Occlude);
  EXPECT_FALSE(off.occluded);
}

TEST(RigFrames, AnythingElseIsUnknown) {
  for (const char* text : {"", "frame", "frame x", "occlude", "occlude 3", "0.1 0.2 0.3 0.01"})
    EXPECT_EQ(parseRigMessage(text).kind, RigMessage::Kind::Unknown) << text;
}

}  // namespace
}  // namespace mocap
}  // namespace prismbot
