// prismbot_rig_plant: the simulated rig's robot body (prismbot.rig): a
// simulated Prism bot's plant, stepped in real time, whose motors are what
// the robot's firmware applies. The firmware is the rig's emulated robot
// (src/prismbot/rig/robot.py), which decodes the radio packets the driver
// sent and tells this program over UDP on loopback:
//   "motors P1 P2 ..."  the PWM of each plant motor (the robot's own wiring applied)
//   "alive"             a packet arrived (any packet: the Prism watchdog's feed)
// With --watchdog S the motors stop S s after the last of either (the Prism
// firmware's rule; 0: none, the stock firmware). The body is the simulator's
// bench (sim/sim_rig.h) without its command latency (the rig's radio path is
// real): the plant, and a motion capture with Motive's noise, latency and
// dropped frames; each pose it delivers goes to the rig's Motive
// (natnet_test_server --poses-port) as "x y yaw age" (m, m, rad, world
// Z-up; age: s since its exposure).
// At --rate Hz the true pose is appended to --log as "t x y yaw pwm...", t
// the wall clock's (s since the epoch, as a test's time.time()).
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "prismbot/common/command_line.h"
#include "prismbot/mocap/net.h"
#include "prismbot/sim/plant_solver.h"
#include "prismbot/sim/sim_rig.h"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) { g_stop = 1; }

const char* const kUsage =
    "usage: prismbot_rig_plant --plant FILE [options]\n"
    "  --plant FILE         the robot's plant (config/plant_*.yaml)\n"
    "  --seed N             (1)\n"
    "  --start X,Y,YAW      m, m, rad (0,0,0)\n"
    "  --motors-port N      UDP port on 127.0.0.1 for the firmware's messages (required)\n"
    "  --poses-port N       UDP port on 127.0.0.1 the poses go to (required)\n"
    "  --rate HZ            true poses per second in --log (120)\n"
    "  --watchdog S         motors off S s after the last packet (2; 0: none)\n"
    "  --log FILE           the true pose and the motors at every pose sent, each\n"
    "                       line stamped with the wall clock\n";

std::vector<double> numbers(const std::string& v, const char* what) {
  std::vector<double> out;
  std::stringstream s(v);
  for (std::string item; std::getline(s, item, ',');) out.push_back(std::stod(item));
  if (out.empty()) throw std::invalid_argument(std::string(what) + ": no numbers in '" + v + "'");
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace prismbot;
  std::string plant_file, log_file, start = "0,0,0";
  int seed = 1, motors_port = 0, poses_port = 0;
  double rate = 120, watchdog = 2.0;
  try {
    CommandLine cl(kUsage);
    cl.option("--plant", [&](const std::string& v) { plant_file = v; })
        .option("--seed", [&](const std::string& v) { seed = std::stoi(v); })
        .option("--start", [&](const std::string& v) { start = v; })
        .option("--motors-port", [&](const std::string& v) { motors_port = std::stoi(v); })
        .option("--poses-port", [&](const std::string& v) { poses_port = std::stoi(v); })
        .option("--rate", [&](const std::string& v) { rate = std::stod(v); })
        .option("--watchdog", [&](const std::string& v) { watchdog = std::stod(v); })
        .option("--log", [&](const std::string& v) { log_file = v; });
    if (!cl.parse(argc, argv)) return 0;
    if (plant_file.empty() || motors_port <= 0 || poses_port <= 0)
      throw std::invalid_argument("--plant, --motors-port and --poses-port are required");
    if (!(rate > 0)) throw std::invalid_argument("--rate must be > 0");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "prismbot_rig_plant: %s\n%s", e.what(), kUsage);
    return 2;
  }
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  try {
    const std::vector<double> s = numbers(start, "--start");
    if (s.size() != 3) throw std::invalid_argument("--start: must be X,Y,YAW");
    sim::PlantConfig config = sim::loadSolvedPlant(plant_file);
    // The command's way to the motors is real here (the driver, the dongle,
    // the firmware's decoding): the model's own latency would count it twice.
    config.latency.command = 0.0;
    sim::SimRig rig(config, static_cast<std::uint64_t>(seed), Pose2D{s[0], s[1], s[2]});
    const sim::PrismPlant& plant = rig.plant();
    const int motors = plant.motors();
    MotorPwm pwm = MotorPwm::zeros(motors);
    rig.sendCommand(0.0, pwm);
    mocap::net::Socket in =
        mocap::net::udpSocket("127.0.0.1", static_cast<std::uint16_t>(motors_port), false);
    mocap::net::Socket out = mocap::net::udpSocket("127.0.0.1", 0, false);
    const sockaddr_in motive =
        mocap::net::address("127.0.0.1", static_cast<std::uint16_t>(poses_port));
    std::ofstream log;
    if (!log_file.empty()) log.open(log_file);
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    double last_packet = -1e9;  // s of plant time
    double next_pose = 0;
    const double dt = config.physics_dt;
    std::fprintf(stderr, "prismbot_rig_plant: %s, %d motors, watchdog %g s\n", plant_file.c_str(),
                 motors, watchdog);
    while (!g_stop) {
      // Every message that came, then one physics step, held to the wall clock.
      mocap::net::Datagram d;
      while (mocap::net::receive({&in}, 0, d) == 0) {
        std::istringstream m(std::string(d.data.begin(), d.data.end()));
        std::string kind;
        m >> kind;
        if (kind == "alive") {
          last_packet = plant.time();
        } else if (kind == "motors") {
          std::vector<unsigned> p;
          for (unsigned x; m >> x;) p.push_back(x);
          if (static_cast<int>(p.size()) != motors) {
            std::fprintf(stderr, "prismbot_rig_plant: %zu PWMs for %d motors, dropped\n", p.size(),
                         motors);
            continue;
          }
          last_packet = plant.time();
          for (int i = 0; i < motors; ++i)
            pwm[i] = static_cast<std::uint16_t>(std::min(p[i], 65535u));
          rig.sendCommand(plant.time(), pwm);
        }
      }
      if (watchdog > 0 && plant.time() - last_packet > watchdog && pwm != MotorPwm::zeros(motors)) {
        pwm = MotorPwm::zeros(motors);
        rig.sendCommand(plant.time(), pwm);
      }
      for (const sim::MocapSample& f : rig.step()) {
        // With the time since its exposure, so that Motive stamps it right.
        char b[128];
        const int n = std::snprintf(b, sizeof b, "%.6f %.6f %.6f %.6f", f.pose.x, f.pose.y,
                                    f.pose.yaw, std::max(0.0, rig.time() - f.stamp));
        mocap::net::sendTo(out, std::vector<std::uint8_t>(b, b + n), motive);
      }
      if (plant.time() >= next_pose) {
        const Pose2D& p = plant.pose();
        if (log) {
          const double wall =
              std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
                  .count();
          log << std::fixed << std::setprecision(4) << wall << std::setprecision(6) << ' ' << p.x
              << ' ' << p.y << ' ' << p.yaw;
          for (int i = 0; i < motors; ++i) log << ' ' << pwm[i];
          log << std::endl;  // whole lines for a reader while it runs
        }
        next_pose += 1.0 / rate;
      }
      const auto due = t0 + std::chrono::duration_cast<Clock::duration>(
                                std::chrono::duration<double>(plant.time() + dt));
      std::this_thread::sleep_until(due);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "prismbot_rig_plant: %s\n", e.what());
    return 1;
  }
  return 0;
}
