// Solving a finite MDP with sparse transitions, minimising expected discounted
// cost: finite-horizon backward induction and (infinite-horizon) policy
// iteration, the thesis' method. ROS-free; the planner builds the MDP from a
// learned model and the path.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace prismbot {
namespace planner {

// Transitions of (state s, action a) are entries [offset[s*A+a], offset[s*A+a+1]).
struct SparseMdp {
  int states = 0;
  int actions = 0;
  std::vector<int> offset;   // states * actions + 1
  std::vector<int> next;     // successor state per entry
  std::vector<double> prob;  // its probability; each (s, a) sums to 1
  std::vector<double> cost;  // stage cost g(s, a), states * actions
};

// Throws std::invalid_argument when shapes, indices or probabilities are off.
void validate(const SparseMdp& mdp, double tolerance = 1e-9);

struct MdpSolution {
  Eigen::VectorXd value;    // expected cost-to-go from each state
  std::vector<int> policy;  // the first action to take in each state
  int iterations = 0;       // backups (induction) or improvement rounds (policy iteration)
};

// value_H = terminal; value_k(s) = min_a g(s, a) + discount * sum_j P(j|s,a) value_{k+1}(j).
// Ties go to the lowest action index.
MdpSolution backwardInduction(const SparseMdp& mdp, int horizon, double discount,
                              const Eigen::VectorXd& terminal);

// Policy iteration from `initial` (all zeros if empty), exact evaluation by a
// linear solve; discount < 1. Stops when the policy no longer changes.
MdpSolution policyIteration(const SparseMdp& mdp, double discount, std::vector<int> initial = {},
                            int max_rounds = 1000);

}  // namespace planner
}  // namespace prismbot
