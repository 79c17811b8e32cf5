#include "prismbot/planner/grid_kernels.h"

#include <cstring>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace prismbot {
namespace planner {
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
constexpr int kBlock = 8;
typedef float Vec __attribute__((vector_size(kLanes * sizeof(float))));
typedef std::int32_t IVec __attribute__((vector_size(kLanes * sizeof(float))));
// One action index (< 256) per lane: a quarter of the cache the best
// values take.
typedef std::uint8_t Actions __attribute__((vector_size(kLanes)));

inline Vec load(const float* p) {
  Vec v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store(float* p, Vec v) { std::memcpy(p, &v, sizeof v); }
inline Actions loadActions(const std::uint8_t* p) {
  Actions v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void storeActions(std::uint8_t* p, Actions v) { std::memcpy(p, &v, sizeof v); }

template <int kVectors>
inline void blockSum(Vec* acc, float init, const float* in, const long* off, const float* w,
                     int entries) {
  for (int v = 0; v < kVectors; ++v) acc[v] = Vec{} + init;
  for (int e = 0; e < entries; ++e) {
    const float* src = in + off[e];
    const float we = w[e];
    for (int v = 0; v < kVectors; ++v) acc[v] += we * load(src + v * kLanes);
  }
}

// Where q < best: best = q and arg = action.
inline void keepBetter(float* best, std::uint8_t* arg, Vec q, std::uint8_t action) {
#if defined(__AVX512F__) && defined(__AVX512BW__) && defined(__AVX512VL__)
  // A compare into a mask register and two masked stores: no blends, no
  // narrowing of the mask to bytes.
  const __mmask16 better = _mm512_cmp_ps_mask(q, _mm512_loadu_ps(best), _CMP_LT_OQ);
  _mm512_mask_storeu_ps(best, better, q);
  _mm_mask_storeu_epi8(arg, better, _mm_set1_epi8(static_cast<char>(action)));
#else
  const Vec b = load(best);
  const IVec better = q < b;  // all ones where q is better
  store(best, better ? q : b);
  const Actions better8 = __builtin_convertvector(better, Actions);
  storeActions(arg, better8 ? (Actions{} + action) : loadActions(arg));
#endif
}

// The first action of a backup: it is the best so far everywhere.
inline void keepFirst(float* best, std::uint8_t* arg, Vec q, std::uint8_t action) {
  store(best, q);
  storeActions(arg, Actions{} + action);
}

}  // namespace

std::size_t slack() { return kLanes; }

void weightedSum(float* out, const float* in, const long* off, const float* w, int entries,
                 std::size_t n) {
  std::size_t j = 0;
  for (; j + kBlock * kLanes <= n; j += kBlock * kLanes) {
    Vec acc[kBlock];
    blockSum<kBlock>(acc, 0.0f, in + j, off, w, entries);
    for (int v = 0; v < kBlock; ++v) store(out + j + v * kLanes, acc[v]);
  }
  for (; j < n; j += kLanes) {  // the last part vector runs into the slack
    Vec acc[1];
    blockSum<1>(acc, 0.0f, in + j, off, w, entries);
    store(out + j, acc[0]);
  }
}

template <bool kFirst>
void backupAll(float* best, std::uint8_t* arg, const float* in, const long* off, const float* w,
               int entries, float cost, std::uint8_t action, std::size_t n) {
  auto keep = [&](std::size_t j, Vec q) {
    if (kFirst) {
      keepFirst(best + j, arg + j, q, action);
    } else {
      keepBetter(best + j, arg + j, q, action);
    }
  };
  std::size_t j = 0;
  for (; j + kBlock * kLanes <= n; j += kBlock * kLanes) {
    Vec q[kBlock];
    blockSum<kBlock>(q, cost, in + j, off, w, entries);
    for (int v = 0; v < kBlock; ++v) keep(j + v * kLanes, q[v]);
  }
  for (; j < n; j += kLanes) {
    Vec q[1];
    blockSum<1>(q, cost, in + j, off, w, entries);
    keep(j, q[0]);
  }
}

void backup(float* best, std::uint8_t* arg, const float* in, const long* off, const float* w,
            int entries, float cost, std::uint8_t action, bool first, std::size_t n) {
  if (first) {
    backupAll<true>(best, arg, in, off, w, entries, cost, action, n);
  } else {
    backupAll<false>(best, arg, in, off, w, entries, cost, action, n);
  }
}

void policyBackup(float* out, const std::uint8_t* policy, const float* in, const long* off,
                  const float* w, int entries, float cost, std::uint8_t action, std::size_t n) {
  for (std::size_t j = 0; j < n; j += kLanes) {  // the last part vector runs into the slack
    Vec acc[1];
    blockSum<1>(acc, cost, in + j, off, w, entries);
    const Vec q = acc[0];
    const IVec mine = __builtin_convertvector(loadActions(policy + j), IVec) == (IVec{} + action);
    store(out + j, mine ? q : load(out + j));
  }
}

void finish(float* __restrict value, const float* __restrict cost, const float* __restrict best,
            std::size_t n) {
  for (std::size_t j = 0; j < n; ++j) value[j] = cost[j] + best[j];
}

}  // namespace kernels
}  // namespace planner
}  // namespace prismbot
