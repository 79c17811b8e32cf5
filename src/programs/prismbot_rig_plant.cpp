// prismbot_rig_plant: the simulated rig's robot bodies (prismbot.rig): each
// a simulated Prism bot's plant, stepped in real time together, whose motors
// are what its robot's firmware applies. The firmwares are the rig's
// emulated robots (src/prismbot/rig/robot.py), which decode the radio
// packets the driver sent and tell this program over UDP on loopback, each
// robot on a port of its own (--motors-port, in the order of --start):
//   "motors P1 P2 ..."  the PWM of each plant motor (the robot's own wiring applied)
//   "alive"             a packet arrived (any packet: the Prism watchdog's feed)
// With --watchdog S a robot's motors stop S s after the last of either (the
// Prism firmware's rule; 0: none, the stock firmware). Each body is the
// simulator's bench (sim/sim_rig.h) without its command latency (the rig's
// radio path is real): the plant, and a motion capture with Motive's noise,
// latency and dropped frames. The bodies' frames are exposed together, on one
// clock, as Motive's cameras expose every body at once. Each frame goes to
// the rig's Motive (natnet_test_server --poses-port) as a frame message of
// mocap/rig_frames.h, K being the robot's index; a body dropped from a frame
// is not listed.
// At --rate Hz each body's true pose is appended to its --log as
// "t x y yaw pwm...", t the wall clock's (s since the epoch, as a test's
// time.time()).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "prismbot/common/command_line.h"
#include "prismbot/mocap/net.h"
#include "prismbot/mocap/rig_frames.h"
#include "prismbot/sim/plant_solver.h"
#include "prismbot/sim/sim_rig.h"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) { g_stop = 1; }

const char* const kUsage =
    "usage: prismbot_rig_plant --plant FILE[,FILE...] [options]\n"
    "  --plant FILES        the robots' plants (config/plant_*.yaml): one for all, or one\n"
    "                       per robot\n"
    "  --seed N             the first robot's; the next ones' count on from it (1)\n"
    "  --start X,Y,YAW[;X,Y,YAW...]  each robot's start, m, m, rad (0,0,0: one robot)\n"
    "  --motors-port N[,N...]  UDP port on 127.0.0.1 for each robot's firmware (required)\n"
    "  --poses-port N       UDP port on 127.0.0.1 the frames go to (required)\n"
    "  --rate HZ            true poses per second in --log (120)\n"
    "  --watchdog S         motors off S s after the last packet (2; 0: none)\n"
    "  --log FILE[,FILE...] each robot's true pose and motors, each line stamped with\n"
    "                       the wall clock\n"
    "  --body-offset DX,DY,DYAW  Motive's rigid body against the robot: its pivot at DX,\n"
    "                       DY (m, the robot's frame) and its x axis DYAW (rad) left of\n"
    "                       the robot's forward (0,0,0)\n";

std::vector<std::string> items(const std::string& v, char sep) {
  std::vector<std::string> out;
  std::stringstream s(v);
  for (std::string item; std::getline(s, item, sep);) out.push_back(item);
  return out;
}

// One robot's body: its bench, what its firmware applies, and its log.
struct Body {
  Body(const prismbot::sim::PlantConfig& c, std::uint64_t seed, const prismbot::Pose2D& start)
      : rig(c, seed, start), pwm(prismbot::MotorPwm::zeros(rig.plant().motors())) {}
  prismbot::sim::SimRig rig;
  prismbot::MotorPwm pwm;
  double last_packet = -1e9;  // s of plant time
  prismbot::mocap::net::Socket in;
  std::ofstream log;
};

}  // namespace

int main(int argc, char** argv) {
  using namespace prismbot;
  std::string plant_files, log_files, starts = "0,0,0", motors_ports, body_offset = "0,0,0";
  int seed = 1, poses_port = 0;
  double rate = 120, watchdog = 2.0;
  try {
    CommandLine cl(kUsage);
    cl.option("--plant", [&](const std::string& v) { plant_files = v; })
        .option("--seed", [&](const std::string& v) { seed = std::stoi(v); })
        .option("--start", [&](const std::string& v) { starts = v; })
        .option("--motors-port", [&](const std::string& v) { motors_ports = v; })
        .option("--poses-port", [&](const std::string& v) { poses_port = std::stoi(v); })
        .option("--rate", [&](const std::string& v) { rate = std::stod(v); })
        .option("--watchdog", [&](const std::string& v) { watchdog = std::stod(v); })
        .option("--log", [&](const std::string& v) { log_files = v; })
        .option("--body-offset", [&](const std::string& v) { body_offset = v; });
    if (!cl.parse(argc, argv)) return 0;
    if (plant_files.empty() || motors_ports.empty() || poses_port <= 0)
      throw std::invalid_argument("--plant, --motors-port and --poses-port are required");
    if (!(rate > 0)) throw std::invalid_argument("--rate must be > 0");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "prismbot_rig_plant: %s\n%s", e.what(), kUsage);
    return 2;
  }
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  try {
    const std::vector<std::string> start = items(starts, ';'), plant = items(plant_files, ','),
                                   ports = items(motors_ports, ','), logs = items(log_files, ',');
    const std::size_t n = start.size();
    if (plant.size() != 1 && plant.size() != n)
      throw std::invalid_argument("--plant: one file, or one for each of the " + std::to_string(n) +
                                  " robots of --start");
    if (ports.size() != n)
      throw std::invalid_argument("--motors-port: one for each of the " + std::to_string(n) +
                                  " robots of --start");
    if (!logs.empty() && logs.size() != n)
      throw std::invalid_argument("--log: one file for each of the " + std::to_string(n) +
                                  " robots of --start");
    const std::vector<double> offset = numberList("--body-offset", body_offset);
    if (offset.size() != 3) throw std::invalid_argument("--body-offset: must be DX,DY,DYAW");
    std::vector<std::unique_ptr<Body>> bodies;
    for (std::size_t k = 0; k < n; ++k) {
      const std::vector<double> s = numberList("--start", start[k]);
      if (s.size() != 3) throw std::invalid_argument("--start: must be X,Y,YAW for each robot");
      sim::PlantConfig config = sim::loadSolvedPlant(plant.size() == 1 ? plant[0] : plant[k]);
      // The command's way to the motors is real here (the driver, the dongle,
      // the firmware's decoding): the model's own latency would count it twice.
      config.latency.command = 0.0;
      bodies.push_back(std::make_unique<Body>(config, static_cast<std::uint64_t>(seed) + k,
                                              Pose2D{s[0], s[1], s[2]}));
      Body& b = *bodies.back();
      b.rig.sendCommand(0.0, b.pwm);
      b.in = mocap::net::udpSocket("127.0.0.1", static_cast<std::uint16_t>(std::stoi(ports[k])),
                                   false);
      if (!logs.empty()) b.log.open(logs[k]);
      std::fprintf(stderr, "prismbot_rig_plant: robot %zu: %s, %d motors, watchdog %g s\n", k,
                   (plant.size() == 1 ? plant[0] : plant[k]).c_str(), b.rig.plant().motors(),
                   watchdog);
    }
    // One clock for every body: their physics steps must be the same.
    const double dt = bodies.front()->rig.plant().config().physics_dt;
    for (const auto& b : bodies) {
      if (b->rig.plant().config().physics_dt != dt)
        throw std::invalid_argument("--plant: the robots' plants step at different physics_dt");
    }
    mocap::net::Socket out = mocap::net::udpSocket("127.0.0.1", 0, false);
    const sockaddr_in motive =
        mocap::net::address("127.0.0.1", static_cast<std::uint16_t>(poses_port));
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    double next_pose = 0;
    double now = 0;  // s of plant time, the same for every body
    while (!g_stop) {
      // Every message that came, then one physics step, held to the wall clock.
      std::vector<mocap::RigBodyPose> frame;
      double frame_age = -1;
      for (std::size_t k = 0; k < n; ++k) {
        Body& b = *bodies[k];
        const int motors = b.rig.plant().motors();
        mocap::net::Datagram d;
        while (mocap::net::receive({&b.in}, 0, d) == 0) {
          std::istringstream m(std::string(d.data.begin(), d.data.end()));
          std::string kind;
          m >> kind;
          if (kind == "alive") {
            b.last_packet = now;
          } else if (kind == "motors") {
            std::vector<unsigned> p;
            for (unsigned x; m >> x;) p.push_back(x);
            if (static_cast<int>(p.size()) != motors) {
              std::fprintf(stderr,
                           "prismbot_rig_plant: robot %zu: %zu PWMs for %d motors, dropped\n", k,
                           p.size(), motors);
              continue;
            }
            b.last_packet = now;
            for (int i = 0; i < motors; ++i)
              b.pwm[i] = static_cast<std::uint16_t>(std::min(p[i], 65535u));
            b.rig.sendCommand(now, b.pwm);
          }
        }
        if (watchdog > 0 && now - b.last_packet > watchdog && b.pwm != MotorPwm::zeros(motors)) {
          b.pwm = MotorPwm::zeros(motors);
          b.rig.sendCommand(now, b.pwm);
        }
        for (const sim::MocapSample& f : b.rig.step()) {
          // With the time since its exposure, so that Motive stamps it right;
          // the bodies' frames are exposed together, so they arrive together.
          frame_age = std::max(0.0, b.rig.time() - f.stamp);
          // What Motive reports: the rigid body's pivot and axes.
          const double c = std::cos(f.pose.yaw), sn = std::sin(f.pose.yaw);
          frame.push_back({k, f.pose.x + c * offset[0] - sn * offset[1],
                           f.pose.y + sn * offset[0] + c * offset[1], f.pose.yaw + offset[2]});
        }
      }
      now = bodies.front()->rig.time();
      if (frame_age >= 0) {
        const std::string text = mocap::formatRigFrame(frame_age, frame);
        mocap::net::sendTo(out, std::vector<std::uint8_t>(text.begin(), text.end()), motive);
      }
      if (now >= next_pose) {
        const double wall =
            std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
                .count();
        for (const auto& b : bodies) {
          if (!b->log.is_open()) continue;
          const Pose2D& p = b->rig.plant().pose();
          b->log << std::fixed << std::setprecision(4) << wall << std::setprecision(6) << ' ' << p.x
                 << ' ' << p.y << ' ' << p.yaw;
          for (int i = 0; i < b->rig.plant().motors(); ++i) b->log << ' ' << b->pwm[i];
          b->log << std::endl;  // whole lines for a reader while it runs
        }
        next_pose += 1.0 / rate;
      }
      const auto due =
          t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(now + dt));
      std::this_thread::sleep_until(due);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "prismbot_rig_plant: %s\n", e.what());
    return 1;
  }
  return 0;
}
