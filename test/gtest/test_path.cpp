#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

#include "prismbot/control/path.h"

using prismbot::control::Path;
using prismbot::control::PathFileInfo;

namespace {

// Arc length of the Gerono lemniscate by brute-force quadrature of |r'(t)|.
double geronoLength(double a, double b) {
  const int n = 2000000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * (i + 0.5) / n;
    sum += std::hypot(-a * std::sin(t), b * std::cos(2 * t)) * 2 * M_PI / n;
  }
  return sum;
}

}  // namespace

TEST(Path, FigureEightHasTheLemniscatesLengthAndSize) {
  const Path p = Path::figureEight(0.3, 0.3);
  EXPECT_TRUE(p.closed());
  EXPECT_NEAR(p.length(), geronoLength(0.3, 0.3), 1e-4);
  double xmin = 1, xmax = -1, ymin = 1, ymax = -1;
  for (const auto& q : p.points()) {
    xmin = std::min(xmin, q.x()), xmax = std::max(xmax, q.x());
    ymin = std::min(ymin, q.y()), ymax = std::max(ymax, q.y());
  }
  EXPECT_NEAR(xmax - xmin, 0.6, 1e-4);  // fits a 0.6 m x 0.3 m volume
  EXPECT_NEAR(ymax - ymin, 0.3, 1e-4);
  // Starts at the right lobe tip, heading +y.
  EXPECT_NEAR(p.pointAt(0).x(), 0.3, 1e-9);
  EXPECT_NEAR(p.headingAt(0), M_PI / 2, 1e-3);
}

TEST(Path, GeronoCurvatureAtTheLobeTipsIsOneOverA) {
  for (double a : {0.2, 0.3, 0.5}) {
    const Path p = Path::figureEight(a, a, 0.001);
    EXPECT_NEAR(std::abs(p.curvatureAt(0.0)), 1.0 / a, 0.01 / a) << "right tip, a = " << a;
    EXPECT_NEAR(std::abs(p.curvatureAt(0.5 * p.length())), 1.0 / a, 0.01 / a) << "left tip";
    // The lobes turn opposite ways: left around one, right around the other.
    EXPECT_LT(p.curvatureAt(0.0) * p.curvatureAt(0.5 * p.length()), 0.0);
  }
}

TEST(Path, ResamplesAtEvenArcLength) {
  const Path p({{0, 0}, {1, 0}, {1, 0.5}}, false, 0.01);
  EXPECT_NEAR(p.length(), 1.5, 1e-12);
  for (std::size_t i = 1; i < p.points().size(); ++i) {
    const double d = (p.points()[i] - p.points()[i - 1]).norm();
    // The corner cuts one segment short; all others are the spacing.
    EXPECT_GT(d, 0.007);
    EXPECT_LT(d, 0.0101);
  }
}

TEST(Path, NearestPointOnAStraightPath) {
  const Path p({{0, 0}, {1, 0}}, false);
  const auto left = p.nearest({0.4, 0.02});
  EXPECT_NEAR(left.s, 0.4, 1e-12);
  EXPECT_NEAR(left.signed_distance, 0.02, 1e-12);
  const auto right = p.nearest({0.7, -0.03});
  EXPECT_NEAR(right.signed_distance, -0.03, 1e-12);
  const auto beyond = p.nearest({1.5, 0});  // past the end: the end point
  EXPECT_NEAR(beyond.s, 1.0, 1e-12);
  EXPECT_NEAR(beyond.distance, 0.5, 1e-12);
}

TEST(Path, NearestAgreesWithBruteForceOverTheFigureEight) {
  const Path p = Path::figureEight(0.3, 0.3);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector2d q(0.8 * std::sin(k * 1.7) * 0.5, 0.4 * std::cos(k * 2.3) * 0.5);
    double best = INFINITY;
    for (int i = 0; i < 200000; ++i) {  // dense samples of the true curve
      const double t = 2 * M_PI * i / 200000;
      best = std::min(
          best, (q - Eigen::Vector2d(0.3 * std::cos(t), 0.3 * std::sin(t) * std::cos(t))).norm());
    }
    // Within the polyline's chord error at 5 mm spacing (spacing^2 * curvature / 8).
    EXPECT_NEAR(p.nearest(q).distance, best, 5e-5) << q.transpose();
  }
}

TEST(Path, LoadsCsvAndYamlAndNamesBadLines) {
  const std::string dir = ::testing::TempDir();
  std::ofstream(dir + "square.csv") << "x,y\n0,0\n0.2,0\n0.2,0.2\n0,0.2\n0,0\n";
  const Path sq = Path::loadFile(dir + "square.csv");
  EXPECT_TRUE(sq.closed());
  EXPECT_NEAR(sq.length(), 0.8, 1e-9);

  std::ofstream(dir + "line.yaml") << "closed: false\npoints:\n  - [0, 0]\n  - [0.5, 0]\n";
  const Path line = Path::loadFile(dir + "line.yaml");
  EXPECT_FALSE(line.closed());
  EXPECT_NEAR(line.length(), 0.5, 1e-9);

  std::ofstream(dir + "bad.csv") << "x,y\n0,0\n0.1,zero\n";
  try {
    Path::loadFile(dir + "bad.csv");
    FAIL() << "accepted a bad line";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3"), std::string::npos) << e.what();
  }
  std::ofstream(dir + "bad.yaml") << "points:\n  - [0, 0]\n  - [1]\n";
  try {
    Path::loadFile(dir + "bad.yaml");
    FAIL() << "accepted a bad point";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("points[1]"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Path::loadFile(dir + "missing.csv"), std::runtime_error);
}

// A 0.3 m square whose first corner is not repeated at the end: loaded as
// written it is open and one side short, and the loader says it looks closed.
TEST(Path, ASquareWithoutItsFirstCornerRepeatedLoadsOpenWithAWarning) {
  const std::string file = ::testing::TempDir() + "square_open_ends.csv";
  {
    std::ofstream out(file);
    out << "x,y\n0,0\n0.3,0\n0.3,0.3\n0,0.3\n";
    ASSERT_TRUE(out.good()) << "cannot write " << file;
  }
  PathFileInfo info;
  const Path open = Path::loadFile(file, 0.005, std::nullopt, &info);
  EXPECT_FALSE(open.closed());
  EXPECT_NEAR(open.length(), 0.9, 1e-9);
  EXPECT_TRUE(info.looksClosed(open.closed(), open.spacing()));
  const std::string said = Path::describeLoaded(file, open, info);
  EXPECT_NE(said.find("open, 0.900 m"), std::string::npos) << said;
  EXPECT_NE(said.find("WARNING: its ends are 0.300 m apart"), std::string::npos) << said;

  PathFileInfo decided;
  const Path closed = Path::loadFile(file, 0.005, true, &decided);  // --closed
  EXPECT_TRUE(closed.closed());
  EXPECT_NEAR(closed.length(), 1.2, 1e-9);
  EXPECT_EQ(Path::describeLoaded(file, closed, decided), file + ": closed, 1.200 m");
  const Path declared_open = Path::loadFile(file, 0.005, false, &decided);  // --open: no warning
  EXPECT_EQ(Path::describeLoaded(file, declared_open, decided), file + ": open, 0.900 m");
}

TEST(Path, AnOpenPathWhoseEndsAreFarApartLoadsWithoutAWarning) {
  const std::string file = ::testing::TempDir() + "l_shape.csv";
  {
    std::ofstream out(file);
    out << "0,0\n0.5,0\n0.5,0.1\n";
    ASSERT_TRUE(out.good());
  }
  PathFileInfo info;
  const Path p = Path::loadFile(file, 0.005, std::nullopt, &info);
  EXPECT_EQ(Path::describeLoaded(file, p, info), file + ": open, 0.600 m");
}

TEST(Path, FastCostMapSearchAgreesWithTheExactProjection) {
  // The planner's coarse-to-fine search against the exact nearest point, at
  // random points around the figure-8 (up to 12 cm off, as a planning window).
  const Path path = Path::figureEight(0.3, 0.3);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> s_of(0.0, path.length()), off(-0.12, 0.12);
  for (int i = 0; i < 2000; ++i) {
    const double s0 = s_of(rng);
    const Eigen::Vector2d p = path.pointAt(s0) + Eigen::Vector2d(off(rng), off(rng));
    const prismbot::control::PathProjection exact = path.nearestInRange(p, s0 - 0.35, s0 + 0.35);
    double distance = 0, heading = 0, s = 0;
    path.distanceAndHeadingInRange(p, s0 - 0.35, s0 + 0.35, distance, heading, s);
    // Exact near the path, where the planner's costs decide; farther out,
    // where many parts of a curve are nearly equidistant, within 2 %.
    const double tolerance = exact.distance < 0.03 ? 1e-9 : 0.02 * exact.distance;
    EXPECT_NEAR(std::abs(distance), exact.distance, tolerance) << "point " << i;
    if (std::abs(std::abs(distance) - exact.distance) < 1e-9) {
      EXPECT_EQ(distance >= 0, exact.signed_distance >= 0) << "point " << i;
    }
  }
}

TEST(Path, ShiftedMovesEveryPointAndKeepsTheShape) {
  const Path p = Path::figureEight(0.3, 0.3);
  const Path q = p.shifted(Eigen::Vector2d(-0.75, 0.2));
  EXPECT_EQ(q.closed(), p.closed());
  EXPECT_NEAR(q.length(), p.length(), 1e-6);
  // The lemniscate's right lobe tip (0.3, 0), moved.
  EXPECT_NEAR((q.pointAt(0.0) - Eigen::Vector2d(-0.45, 0.2)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(q.headingAt(0.1), p.headingAt(0.1), 1e-5);  // resampled once more
}
