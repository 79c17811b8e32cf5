#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "prismbot/control/mdp_strategy.h"
#include "prismbot/control/tracking.h"

using namespace prismbot;
using namespace prismbot::control;

namespace {

std::shared_ptr<const planner::MotionModel> thesisTable() {
  return planner::loadMotionModel(std::string(PRISMBOT_CONFIG_DIR) +
                                  "/models/recovered_table_5_1_gaussian_table.yaml");
}

MdpParams params(const std::string& decision) {
  MdpParams p;
  p.decision = decision;
  p.w1 = 300, p.w2 = 30000, p.grid.nx = p.grid.ny = 41, p.grid.nh = 36, p.grid.cell = 0.0025;
  return p;
}

// The turn (rad per step, positive left) of the pair a strategy sends at a pose
// beside a straight path along +x.
double turnAt(const std::string& decision, double y, double yaw) {
  const auto model = thesisTable();
  MdpStrategy mdp(params(decision), model);
  const Path path({{-1.0, 0.0}, {1.0, 0.0}}, false);
  PathTracker tracker(path);
  const Pose2D pose{0.0, y, yaw};
  return model->predict(mdp.decide(0.0, pose, tracker.update(pose), path)).mean.z();
}

}  // namespace

// Geometry, not the planner's numbers: a robot beside the path turns towards
// it, one aimed away turns back, with either way of picking the action.
TEST(MdpStrategy, SteersBackTowardsAStraightPath) {
  for (const std::string decision : {"held", "instant"}) {
    EXPECT_LT(turnAt(decision, 0.004, 0.0), 0.0) << decision << ": left of the path";
    EXPECT_GT(turnAt(decision, -0.004, 0.0), 0.0) << decision << ": right of the path";
    EXPECT_LT(turnAt(decision, 0.0, 0.3), 0.0) << decision << ": aimed left";
    EXPECT_GT(turnAt(decision, 0.0, -0.3), 0.0) << decision << ": aimed right";
  }
}

TEST(MdpStrategy, UnknownDecisionIsRefusedByName) {
  try {
    MdpStrategy mdp(params("sometimes"), thesisTable());
    FAIL() << "accepted decision: sometimes";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mdp/decision"), std::string::npos) << e.what();
  }
}
