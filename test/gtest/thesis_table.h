// Thesis Table 5.1 read straight from data/thesis (mm -> m): the independent
// expectation the plant tests compare against.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

struct ThesisCell {
  double left, right;
  Eigen::Vector3d mean, std;
};

inline std::vector<ThesisCell> loadThesisTable() {
  const std::string file =
      std::string(PRISMBOT_DATA_DIR) + "/thesis/prism_bot_gaussian_table_5_1.csv";
  std::ifstream in(file);
  EXPECT_TRUE(in.good()) << "cannot open " << file;
  std::vector<ThesisCell> cells;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream f(line);
    ThesisCell c;
    double dxm, dxs, dym, dys, dam, das;
    f >> c.left >> c.right >> dxm >> dxs >> dym >> dys >> dam >> das;
    c.mean = Eigen::Vector3d(dxm * 1e-3, dym * 1e-3, dam);
    c.std = Eigen::Vector3d(dxs * 1e-3, dys * 1e-3, das);
    cells.push_back(c);
  }
  EXPECT_EQ(cells.size(), 16u);
  return cells;
}

inline std::string defaultPlantFile() {
  return std::string(PRISMBOT_CONFIG_DIR) + "/plant_default.yaml";
}
