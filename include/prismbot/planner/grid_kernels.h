// The planner's inner loops over contiguous cells, in their own file so that
// only they are compiled for this machine's vector units (see CMakeLists.txt).
// A kernel is `entries` (offset, weight) pairs: out[j] = sum_e w[e] * in[j + off[e]].
#pragma once

#include <cstddef>
#include <cstdint>

namespace prismbot {
namespace planner {
namespace kernels {

// The kernels work in whole vectors: they read and write up to slack() floats
// past n (of out, best, arg, and in + off), which the caller allocates.
std::size_t slack();

// out[j] = sum_e w[e] * in[j + off[e]], j in [0, n)
void weightedSum(float* out, const float* in, const long* off, const float* w, int entries,
                 std::size_t n);
// q = cost + sum_e w[e] * in[j + off[e]] (w holds the discount); where q < best[j], or
// everywhere for the first action backed up: best[j] = q and arg[j] = action.
void backup(float* best, std::uint8_t* arg, const float* in, const long* off, const float* w,
            int entries, float cost, std::uint8_t action, bool first, std::size_t n);

// Where policy[j] == action: out[j] = cost + sum_e w[e] * in[j + off[e]].
void policyBackup(float* out, const std::uint8_t* policy, const float* in, const long* off,
                  const float* w, int entries, float cost, std::uint8_t action, std::size_t n);

// value[j] = cost[j] + best[j]
void finish(float* value, const float* cost, const float* best, std::size_t n);

}  // namespace kernels
}  // namespace planner
}  // namespace prismbot
