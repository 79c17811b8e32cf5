#include "mdp_solver.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace prismbot {
namespace planner {
namespace {

// Q(s, a) = g(s, a) + discount * E[value(next)].
double backup(const SparseMdp& m, int s, int a, double discount, const Eigen::VectorXd& value) {
  const int k = s * m.actions + a;
  double expected = 0.0;
  for (int e = m.offset[k]; e < m.offset[k + 1]; ++e) expected += m.prob[e] * value[m.next[e]];
  return m.cost[k] + discount * expected;
}

}  // namespace

void validate(const SparseMdp& m, double tolerance) {
  auto fail = [](const std::string& why) { throw std::invalid_argument("MDP: " + why); };
  if (m.states < 1 || m.actions < 1) fail("needs at least one state and one action");
  const std::size_t pairs =
      static_cast<std::size_t>(m.states) * static_cast<std::size_t>(m.actions);
  if (m.offset.size() != pairs + 1 || m.cost.size() != pairs)
    fail("offset or cost has the wrong size");
  if (m.next.size() != m.prob.size() || m.offset.front() != 0 ||
      static_cast<std::size_t>(m.offset.back()) != m.next.size()) {
    fail("offset does not cover the transitions");
  }
  for (std::size_t k = 0; k < pairs; ++k) {
    if (m.offset[k + 1] < m.offset[k]) fail("offsets must not decrease");
    if (!std::isfinite(m.cost[k])) fail("non-finite stage cost");
    double sum = 0.0;
    for (int e = m.offset[k]; e < m.offset[k + 1]; ++e) {
      if (m.next[e] < 0 || m.next[e] >= m.states) fail("successor out of range");
      if (!(m.prob[e] >= 0.0)) fail("negative or non-finite probability");
      sum += m.prob[e];
    }
    if (std::abs(sum - 1.0) > tolerance) {
      fail("transition mass of state " + std::to_string(k / m.actions) + ", action " +
           std::to_string(k % m.actions) + " sums to " + std::to_string(sum));
    }
  }
}

MdpSolution backwardInduction(const SparseMdp& m, int horizon, double discount,
                              const Eigen::VectorXd& terminal) {
  if (horizon < 1) throw std::invalid_argument("MDP: horizon must be at least 1");
  if (terminal.size() != m.states)
    throw std::invalid_argument("MDP: terminal value has the wrong size");
  Eigen::VectorXd value = terminal, next_value(m.states);
  MdpSolution sol;
  sol.policy.assign(static_cast<std::size_t>(m.states), 0);
  for (int stage = 0; stage < horizon; ++stage) {
    for (int s = 0; s < m.states; ++s) {
      double best = std::numeric_limits<double>::infinity();
      for (int a = 0; a < m.actions; ++a) {
        const double q = backup(m, s, a, discount, value);
        if (q < best) {
          best = q;
          sol.policy[static_cast<std::size_t>(s)] = a;
        }
      }
      next_value[s] = best;
    }
    value.swap(next_value);
  }
  sol.value = value;
  sol.iterations = horizon;
  return sol;
}

MdpSolution policyIteration(const SparseMdp& m, double discount, std::vector<int> policy,
                            int max_rounds) {
  if (!(discount >= 0.0 && discount < 1.0)) {
    throw std::invalid_argument("MDP: policy iteration needs a discount in [0, 1)");
  }
  if (policy.empty()) policy.assign(static_cast<std::size_t>(m.states), 0);
  if (static_cast<int>(policy.size()) != m.states)
    throw std::invalid_argument("MDP: initial policy size");
  MdpSolution sol;
  for (int round = 1; round <= max_rounds; ++round) {
    // Evaluation: (I - discount * P_pi) v = g_pi, solved exactly.
    Eigen::MatrixXd a = Eigen::MatrixXd::Identity(m.states, m.states);
    Eigen::VectorXd g(m.states);
    for (int s = 0; s < m.states; ++s) {
      const int k = s * m.actions + policy[static_cast<std::size_t>(s)];
      g[s] = m.cost[k];
      for (int e = m.offset[k]; e < m.offset[k + 1]; ++e) a(s, m.next[e]) -= discount * m.prob[e];
    }
    sol.value = a.partialPivLu().solve(g);
    // Improvement: keep the current action unless another is strictly better.
    bool changed = false;
    for (int s = 0; s < m.states; ++s) {
      int& current = policy[static_cast<std::size_t>(s)];
      double best = backup(m, s, current, discount, sol.value);
      for (int act = 0; act < m.actions; ++act) {
        const double q = backup(m, s, act, discount, sol.value);
        if (q < best - 1e-12 * (1.0 + std::abs(best))) {
          best = q;
          current = act;
          changed = true;
        }
      }
    }
    sol.iterations = round;
    if (!changed) break;
  }
  sol.policy = policy;
  return sol;
}

}  // namespace planner
}  // namespace prismbot
