// The MDP solvers against brute-force enumeration of every policy on small random MDPs.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "mdp_solver.h"

using namespace prismbot::planner;

namespace {

SparseMdp randomMdp(int states, int actions, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> count(1, std::min(3, states));
  std::uniform_int_distribution<int> pick(0, states - 1);
  SparseMdp m;
  m.states = states;
  m.actions = actions;
  m.offset.push_back(0);
  for (int k = 0; k < states * actions; ++k) {
    const int n = count(rng);
    std::vector<double> w(n);
    double sum = 0;
    for (double& x : w) sum += (x = unit(rng) + 0.05);
    for (int i = 0; i < n; ++i) {
      m.next.push_back(pick(rng));  // repeats allowed: they simply add up
      m.prob.push_back(w[i] / sum);
    }
    m.offset.push_back(static_cast<int>(m.next.size()));
    m.cost.push_back(unit(rng) * 3.0);
  }
  return m;
}

Eigen::VectorXd stageValue(const SparseMdp& m, const std::vector<int>& pi, double discount,
                           const Eigen::VectorXd& next) {
  Eigen::VectorXd v(m.states);
  for (int s = 0; s < m.states; ++s) {
    const int k = s * m.actions + pi[s];
    double e = 0;
    for (int j = m.offset[k]; j < m.offset[k + 1]; ++j) e += m.prob[j] * next[m.next[j]];
    v[s] = m.cost[k] + discount * e;
  }
  return v;
}

// All deterministic stationary policies, in lexicographic order.
std::vector<std::vector<int>> allPolicies(int states, int actions) {
  std::vector<std::vector<int>> out;
  std::vector<int> pi(states, 0);
  while (true) {
    out.push_back(pi);
    int s = 0;
    while (s < states && ++pi[s] == actions) pi[s++] = 0;
    if (s == states) return out;
  }
}

}  // namespace

TEST(MdpSolver, BackwardInductionEqualsEveryNonStationaryPolicyEnumerated) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const int S = 3, A = 2, H = 3;
    const double discount = 0.9;
    const SparseMdp m = randomMdp(S, A, rng);
    validate(m);
    Eigen::VectorXd terminal = Eigen::VectorXd::Random(S);
    const auto stationary = allPolicies(S, A);  // 8 per stage: 512 non-stationary policies
    Eigen::VectorXd best = Eigen::VectorXd::Constant(S, INFINITY);
    Eigen::VectorXd best_first[2] = {Eigen::VectorXd::Constant(S, INFINITY),
                                     Eigen::VectorXd::Constant(S, INFINITY)};
    for (const auto& p0 : stationary) {
      for (const auto& p1 : stationary) {
        for (const auto& p2 : stationary) {
          const Eigen::VectorXd v = stageValue(
              m, p0, discount, stageValue(m, p1, discount, stageValue(m, p2, discount, terminal)));
          best = best.cwiseMin(v);
          for (int s = 0; s < S; ++s) best_first[p0[s]][s] = std::min(best_first[p0[s]][s], v[s]);
        }
      }
    }
    const MdpSolution sol = backwardInduction(m, H, discount, terminal);
    for (int s = 0; s < S; ++s) {
      EXPECT_NEAR(sol.value[s], best[s], 1e-9) << "trial " << trial << " state " << s;
      // Its first action is one that an optimal policy takes.
      EXPECT_NEAR(best_first[sol.policy[s]][s], best[s], 1e-9);
    }
  }
}

TEST(MdpSolver, PolicyIterationEqualsEveryStationaryPolicyEnumerated) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const int S = 4, A = 3;
    const double discount = 0.9;
    const SparseMdp m = randomMdp(S, A, rng);
    Eigen::VectorXd best = Eigen::VectorXd::Constant(S, INFINITY);
    for (const auto& pi : allPolicies(S, A)) {  // 81 policies, each evaluated exactly
      Eigen::MatrixXd lhs = Eigen::MatrixXd::Identity(S, S);
      Eigen::VectorXd g(S);
      for (int s = 0; s < S; ++s) {
        const int k = s * A + pi[s];
        g[s] = m.cost[k];
        for (int j = m.offset[k]; j < m.offset[k + 1]; ++j)
          lhs(s, m.next[j]) -= discount * m.prob[j];
      }
      best = best.cwiseMin(lhs.fullPivLu().solve(g));
    }
    std::uniform_int_distribution<int> act(0, A - 1);
    std::vector<int> random_start(S);
    for (int& a : random_start) a = act(rng);  // the thesis starts from a random policy
    const MdpSolution pi = policyIteration(m, discount, random_start);
    for (int s = 0; s < S; ++s) EXPECT_NEAR(pi.value[s], best[s], 1e-9) << "trial " << trial;
    // Where they should agree: a long enough horizon is the discounted problem.
    const MdpSolution bi = backwardInduction(m, 400, discount, Eigen::VectorXd::Zero(S));
    for (int s = 0; s < S; ++s) EXPECT_NEAR(bi.value[s], pi.value[s], 1e-9);
    // Its first action is optimal: taking it, then acting optimally, costs the optimum.
    const Eigen::VectorXd q = stageValue(m, bi.policy, discount, pi.value);
    for (int s = 0; s < S; ++s) EXPECT_NEAR(q[s], best[s], 1e-9);
  }
}

TEST(MdpSolver, ValidateNamesWhatIsWrong) {
  std::mt19937 rng(3);
  SparseMdp m = randomMdp(3, 2, rng);
  m.prob[0] += 0.01;
  try {
    validate(m);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("state 0, action 0 sums to"), std::string::npos)
        << e.what();
  }
  m = randomMdp(3, 2, rng);
  m.next[1] = 7;
  EXPECT_THROW(validate(m), std::invalid_argument);
  EXPECT_THROW(backwardInduction(m, 0, 0.9, Eigen::VectorXd::Zero(3)), std::invalid_argument);
  EXPECT_THROW(policyIteration(m, 1.0), std::invalid_argument);
}
