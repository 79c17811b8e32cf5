// prismbot_solve_plant: solves a plant file's hidden table from its observed
// one and says whether the solved plant, measured the thesis' way, gives the
// observation back; --print shows the hidden table beside the observed one.
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "prismbot/common/command_line.h"
#include "prismbot/sim/plant_solver.h"

namespace {

const char* const kUsage =
    "usage: prismbot_solve_plant PLANT.yaml [--disable EFFECT]... [--print]\n"
    "Solves the plant's hidden steady table and noise so that a collection measured the\n"
    "thesis' way reproduces its observed table; exits 1 when it cannot.\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace prismbot::sim;
  try {
    std::string file;
    std::vector<std::string> disabled;
    bool print = false;
    prismbot::CommandLine cl(kUsage);
    cl.option("--disable", [&](const std::string& v) { disabled.push_back(v); })
        .flag("--print", [&] { print = true; })
        .positional([&](const std::string& v) {
          if (!file.empty()) throw std::invalid_argument("one plant file, not '" + v + "' too");
          file = v;
        });
    if (!cl.parse(argc, argv)) return 0;
    if (file.empty()) throw std::invalid_argument("a plant file is required (see --help)");
    const PlantConfig c = loadSolvedPlant(file, disabled);
    if (print) {
      std::cout << "pwm per motor   observed dx dy (mm) dyaw (rad)  ->  hidden dx dy dyaw | "
                   "observed spread -> injected spread\n"
                << std::fixed;
      for (std::size_t k = 0; k < c.table.cells(); ++k) {
        const auto m = c.table.cellMean(k), h = c.steady.cellMean(k);
        const auto s = c.table.cellStd(k), q = c.steady.cellStd(k);
        std::cout << std::setprecision(0);
        for (unsigned v : c.table.cellPwm(k)) std::cout << std::setw(6) << v;
        std::cout << std::setprecision(3) << "  " << m.x() * 1e3 << " " << m.y() * 1e3 << " "
                  << m.z() << "  ->  " << h.x() * 1e3 << " " << h.y() * 1e3 << " " << h.z() << " | "
                  << s.x() * 1e3 << " " << s.y() * 1e3 << " " << s.z() << " -> " << q.x() * 1e3
                  << " " << q.y() * 1e3 << " " << q.z() << "\n";
      }
    }
    const bool holds = c.solve.holds();
    std::cout << c.name
              << ": solved; measured the thesis' way on fresh draws, held to the criterion of a\n  "
                 "collection of "
              << c.solve.repeats << " steps per pair, it "
              << (holds ? "REPRODUCES" : "DOES NOT REPRODUCE") << " its observed table (worst mean "
              << std::setprecision(2) << c.solve.worst_mean << ", worst spread "
              << c.solve.worst_spread << " of the allowed difference)\n";
    return holds ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "prismbot_solve_plant: " << e.what() << "\n";
    return 2;
  }
}
