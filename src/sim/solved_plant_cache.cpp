#include "prismbot/sim/solved_plant_cache.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>

#include "prismbot/common/home_dir.h"

namespace prismbot {
namespace sim {
namespace {

constexpr const char* kVersion = "prismbot-solved-plant/1";

// FNV-1a, 64 bit: stable across runs and machines (std::hash is neither).
std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string cacheDir() {
  if (const char* dir = std::getenv("PRISMBOT_PLANT_CACHE")) return dir;
  return rosHomeDir("solved_plants");
}

}  // namespace

std::string solvedPlantCacheFile(const std::string& plant_file,
                                 const std::vector<std::string>& disabled) {
  const std::string dir = cacheDir();
  if (dir.empty() || dir == "off") return "";
  std::ifstream in(plant_file, std::ios::binary);
  if (!in) return "";
  std::string key((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  key += std::string("\n") + kVersion;
  // The program's own build: a rebuilt simulator or solver solves afresh.
  struct stat exe {};
  if (::stat("/proc/self/exe", &exe) != 0) return "";
  key += "\n" + std::to_string(exe.st_mtim.tv_sec) + "." + std::to_string(exe.st_mtim.tv_nsec) +
         " " + std::to_string(exe.st_size);
  for (const std::string& e : disabled) key += "\n-" + e;
  char name[32];
  std::snprintf(name, sizeof name, "%016llx.txt", static_cast<unsigned long long>(fnv1a(key)));
  return dir + "/" + name;
}

bool readSolvedPlant(const std::string& cache_file, PlantConfig& config) {
  if (cache_file.empty()) return false;
  std::ifstream in(cache_file);
  std::string version;
  std::size_t cells = 0;
  int motors = 0;
  SolveSummary s;
  if (!(in >> version >> cells >> motors >> s.worst_mean >> s.worst_spread >> s.repeats) ||
      version != kVersion || cells != config.table.cells() || motors != config.table.motors()) {
    return false;
  }
  std::vector<Eigen::Vector3d> mean(cells), std(cells);
  for (std::size_t k = 0; k < cells; ++k) {
    for (int a = 0; a < 3; ++a) in >> mean[k][a];
    for (int a = 0; a < 3; ++a) in >> std[k][a];
  }
  if (!in) return false;
  config.steady = MotionTable(config.table.levels(), mean, std, config.table.stepDt(), motors);
  s.solved = true;
  config.solve = s;
  return true;
}

void writeSolvedPlant(const std::string& cache_file, const PlantConfig& config) {
  if (cache_file.empty() || !config.solve.solved) return;
  if (!makeDirs(cache_file.substr(0, cache_file.rfind('/')))) return;
  std::ostringstream out;
  out.precision(17);
  const MotionTable& t = config.steady;
  out << kVersion << " " << t.cells() << " " << t.motors() << " " << config.solve.worst_mean << " "
      << config.solve.worst_spread << " " << config.solve.repeats << "\n";
  for (std::size_t k = 0; k < t.cells(); ++k) {
    for (int a = 0; a < 3; ++a) out << t.cellMean(k)[a] << " ";
    for (int a = 0; a < 3; ++a) out << t.cellStd(k)[a] << (a == 2 ? "\n" : " ");
  }
  // Written aside and renamed, so a reader never sees half a file.
  const std::string tmp = cache_file + ".tmp" + std::to_string(::getpid());
  std::ofstream f(tmp);
  f << out.str();
  f.close();
  if (f) std::rename(tmp.c_str(), cache_file.c_str());
  std::remove(tmp.c_str());
}

}  // namespace sim
}  // namespace prismbot
