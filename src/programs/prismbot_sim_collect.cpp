// prismbot_sim_collect: a system-identification run against the simulated robot,
// written straight to a bag with the topics a live `collect.launch` records
// (cmd, pose, excitation, tf), on the same clock, without a ROS master. Fast
// and deterministic for a seed: what the tests and the main job collect with.
#include <geometry_msgs/PoseStamped.h>
#include <rosbag/bag.h>
#include <tf2_msgs/TFMessage.h>

#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "prismbot/ExcitationStep.h"
#include "prismbot/MotorCommand.h"
#include "prismbot/collect/command_list.h"
#include "prismbot/collect/excitation_schedule.h"
#include "prismbot/common/command_line.h"
#include "prismbot/common/ros_motor_command.h"
#include "prismbot/common/ros_pose.h"
#include "prismbot/eval/eval_options.h"
#include "prismbot/sim/plant_solver.h"
#include "prismbot/sim/sim_rig.h"

namespace {

const char* const kUsage =
    "usage: prismbot_sim_collect --out FILE.bag [options]\n"
    "Runs the excitation schedule on the simulated Prism bot and records it to a bag.\n\n"
    "  --out FILE          bag to write (required)\n"
    "  --plant FILE        simulated robot (YAML)            [config/plant_default.yaml]\n"
    "  --seed N            plant and schedule seed           [1]\n"
    "  --repeats N         usable steps per PWM pair         [20]\n"
    "  --return MODE       steering back: steer (the thesis robot) or seen (any\n"
    "                      placement: the pair seen to bring it closest) [steer]\n"
    "  --levels A,B,...    PWM levels on each motor          [0,10000,20000,30000]\n"
    "  --commands FILE     send these commands (one per line, a PWM per motor)\n"
    "                      instead of the levels' grid, each --repeats times\n"
    "  --step S            seconds each command is held      [0.5]\n"
    "  --delay-probes N    after the design, N delay probes (a still step, then\n"
    "                      every motor at the top level; 2 steps each, not for\n"
    "                      the table, for fit_plant's delays) [0]\n"
    "  --robot NAME        namespace of the topics           [prismbot]\n"
    "  --disable EFFECT    switch a plant effect off; repeatable\n"
    "  --quiet             no progress bar\n";

void progress(const prismbot::collect::ExcitationSchedule& s, double t) {
  const double f = static_cast<double>(s.usableSteps()) / static_cast<double>(s.totalUsableSteps());
  const int width = 30, filled = static_cast<int>(f * width);
  int least = 1 << 30;
  for (int c : s.usableCounts()) least = std::min(least, c);
  std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, '.') << "] "
            << std::setw(5) << s.usableSteps() << "/" << s.totalUsableSteps() << " steps, "
            << s.returnSteps() << " returns, fewest per pair " << least << ", " << std::fixed
            << std::setprecision(0) << t << " s robot time" << std::flush;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace prismbot;
  try {
    std::string out, plant_file = eval::defaultConfigDir() + "/plant_default.yaml",
                     robot = "prismbot";
    collect::ExcitationParams ex;
    std::vector<std::string> disabled;
    bool quiet = false;
    CommandLine cl(kUsage);
    cl.option("--out", out)
        .option("--plant", plant_file)
        .option("--seed",
                [&](const std::string& v) {
                  ex.seed = static_cast<std::uint64_t>(wholeNumber("--seed", v, 0, 1LL << 53));
                })
        .option("--return", ex.return_mode)
        .option("--repeats",
                [&](const std::string& v) {
                  ex.repeats = static_cast<int>(wholeNumber("--repeats", v, 1, 100000));
                })
        .option("--levels", [&](const std::string& v) { ex.levels = numberList("--levels", v); })
        .option("--commands",
                [&](const std::string& v) { ex.commands = collect::loadCommandList(v); })
        .option("--step", [&](const std::string& v) { ex.step = realNumber("--step", v, 0, 1e4); })
        .option("--delay-probes",
                [&](const std::string& v) {
                  ex.delay_probes = static_cast<int>(wholeNumber("--delay-probes", v, 0, 100000));
                })
        .option("--robot", robot)
        .option("--disable", [&](const std::string& v) { disabled.push_back(v); })
        .flag("--quiet", [&] { quiet = true; });
    if (!cl.parse(argc, argv)) return 0;
    if (out.empty()) throw std::invalid_argument("--out FILE.bag is required");
    const sim::PlantConfig plant = sim::loadSolvedPlant(plant_file, disabled);
    ex.motors = plant.table.motors();  // the robot is the plant
    collect::ExcitationSchedule schedule(ex);

    const double base = 1.0;  // s: ROS time of the run's start (0 means unset to ROS)
    const std::string ns = "/" + robot + "/";
    const Pose2D start{0.5 * (ex.area.x_min + ex.area.x_max), 0.5 * (ex.area.y_min + ex.area.y_max),
                       0.0};
    sim::SimRig rig(plant, ex.seed, start);
    rosbag::Bag bag;
    bag.open(out, rosbag::bagmode::Write);

    Pose2D latest = start;
    double next_step = 0.0;
    const double eps = 1e-9;
    std::size_t steps_written = 0;
    while (!schedule.done() || rig.time() < next_step - eps) {
      if (rig.time() >= next_step - eps) {
        const double now = rig.time();
        const collect::ExcitationStep s = schedule.next(latest);
        rig.sendCommand(now, s.pwm);
        const ros::Time stamp(base + now);
        const MotorCommand cmd = ros_util::motorCommand(s.pwm, stamp);
        bag.write(ns + "cmd", stamp, cmd);
        prismbot::ExcitationStep step;
        step.header.stamp = stamp;
        step.index = s.index;
        step.pwm = cmd.pwm;
        step.duration = ex.step;
        step.usable = s.usable;
        step.probe = s.probe;
        bag.write(ns + "excitation", stamp, step);
        next_step = now + ex.step;
        if (!quiet && ++steps_written % 20 == 0) progress(schedule, now);
      }
      for (const sim::MocapSample& f : rig.step()) {
        latest = f.pose;
        geometry_msgs::PoseStamped pose;
        pose.header.stamp = ros::Time(base + f.stamp);
        pose.header.frame_id = "world";
        ros_util::setPlanarPose(pose.pose, f.pose.x, f.pose.y, f.pose.yaw);
        const ros::Time arrival(base + rig.time());
        bag.write(ns + "pose", arrival, pose);
        tf2_msgs::TFMessage tf;
        tf.transforms.resize(1);
        tf.transforms[0].header = pose.header;
        tf.transforms[0].child_frame_id = robot + "/base_link";
        tf.transforms[0].transform.translation.x = f.pose.x;
        tf.transforms[0].transform.translation.y = f.pose.y;
        tf.transforms[0].transform.rotation = pose.pose.orientation;
        bag.write("/tf", arrival, tf);
      }
    }
    // Leave the robot stopped, as the live collector does.
    const MotorCommand stop =
        ros_util::motorCommand(MotorPwm::zeros(ex.motors), ros::Time(base + rig.time()));
    bag.write(ns + "cmd", stop.header.stamp, stop);
    bag.close();
    if (!quiet) progress(schedule, rig.time()), std::cerr << "\n";
    std::cout << "wrote " << out << ": " << schedule.totalUsableSteps() << " usable steps ("
              << schedule.commands() << " commands x " << ex.repeats << "), "
              << schedule.returnSteps() << " return steps, " << schedule.probeSteps()
              << " delay-probe steps, " << rig.time() << " s (" << rig.time() / 60.0
              << " min) of robot time\n";
  } catch (const std::exception& e) {
    std::cerr << "prismbot_sim_collect: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
