#include "prismbot/control/grid_kernels.h"

#include <cstring>

namespace prismbot {
namespace control {
namespace kernels {

namespace {

// One vector register of floats (GCC/Clang vector extensions: the widest this
// CPU has), and blocks of kBlock registers: the sums stay in registers while a
// kernel's entries stream past, and the independent sums hide the latency of
// the multiply-adds.
#if defined(__AVX512F__)
constexpr std::size_t kLanes = 16;
#elif defined(__AVX__)
constexpr std::size_t kLanes = 8;
#else
constexpr std::size_t kLanes = 4;
#endif
constexpr int kBlock = 6;
typedef float Vec __attribute__((vector_size(kLanes * sizeof(float))));
typedef std::int32_t IVec __attribute__((vector_size(kLanes * sizeof(float))));

inline Vec load(const float* p) {
  Vec v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store(float* p, Vec v) { std::memcpy(p, &v, sizeof v); }
inline IVec loadInt(const std::int32_t* p) {
  IVec v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void storeInt(std::int32_t* p, IVec v) { std::memcpy(p, &v, sizeof v); }

template <int kVectors>
inline void blockSum(Vec* acc, const float* in, const long* off, const float* w, int entries) {
  for (int v = 0; v < kVectors; ++v) acc[v] = Vec{} + 0.0f;
  for (int e = 0; e < entries; ++e) {
    const float* src = in + off[e];
    const float we = w[e];
    for (int v = 0; v < kVectors; ++v) acc[v] += we * load(src + v * kLanes);
  }
}

template <int kVectors>
inline void keepBetterBlock(float* best, std::int32_t* arg, const Vec* acc, float cost,
                            float discount, std::int32_t action) {
  for (int v = 0; v < kVectors; ++v) {
    const Vec q = cost + discount * acc[v];
    const Vec b = load(best + v * kLanes);
    const IVec better = q < b;  // all ones where q is better
    store(best + v * kLanes, better ? q : b);
    storeInt(arg + v * kLanes, better ? (IVec{} + action) : loadInt(arg + v * kLanes));
  }
}

}  // namespace

std::size_t slack() { return kLanes; }

void weightedSum(float* out, const float* in, const long* off, const float* w, int entries,
                 std::size_t n) {
  std::size_t j = 0;
  for (; j + kBlock * kLanes <= n; j += kBlock * kLanes) {
    Vec acc[kBlock];
    blockSum<kBlock>(acc, in + j, off, w, entries);
    for (int v = 0; v < kBlock; ++v) store(out + j + v * kLanes, acc[v]);
  }
  for (; j < n; j += kLanes) {  // the last part vector runs into the slack
    Vec acc[1];
    blockSum<1>(acc, in + j, off, w, entries);
    store(out + j, acc[0]);
  }
}

void backup(float* best, std::int32_t* arg, const float* in, const long* off, const float* w,
            int entries, float cost, float discount, std::int32_t action, std::size_t n) {
  std::size_t j = 0;
  for (; j + kBlock * kLanes <= n; j += kBlock * kLanes) {
    Vec acc[kBlock];
    blockSum<kBlock>(acc, in + j, off, w, entries);
    keepBetterBlock<kBlock>(best + j, arg + j, acc, cost, discount, action);
  }
  for (; j < n; j += kLanes) {
    Vec acc[1];
    blockSum<1>(acc, in + j, off, w, entries);
    keepBetterBlock<1>(best + j, arg + j, acc, cost, discount, action);
  }
}

void policyBackup(float* out, const std::int32_t* policy, const float* in, const long* off,
                  const float* w, int entries, float cost, float discount, std::int32_t action,
                  std::size_t n) {
  for (std::size_t j = 0; j < n; j += kLanes) {  // the last part vector runs into the slack
    Vec acc[1];
    blockSum<1>(acc, in + j, off, w, entries);
    const Vec q = cost + discount * acc[0];
    const IVec mine = loadInt(policy + j) == (IVec{} + action);
    store(out + j, mine ? q : load(out + j));
  }
}

void finish(float* __restrict value, std::uint8_t* __restrict policy, const float* __restrict cost,
            const float* __restrict best, const std::int32_t* __restrict arg, std::size_t n) {
  for (std::size_t j = 0; j < n; ++j) {
    value[j] = cost[j] + best[j];
    policy[j] = static_cast<std::uint8_t>(arg[j]);
  }
}

}  // namespace kernels
}  // namespace control
}  // namespace prismbot
