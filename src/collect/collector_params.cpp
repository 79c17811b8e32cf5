#include "prismbot/collect/collector_params.h"

namespace prismbot {
namespace collect {

const ParamTable& collectorParamTable() {
  static const CollectorParams d;
  static const ExcitationParams& e = d.excitation;
  static const ParamTable table("prismbot/Collector",
                                {
                                    {"robot_file", d.robot},
                                    {"levels", e.levels, 0, 65535},
                                    {"commands_file", d.commands_file},
                                    {"repeats", e.repeats, 1, 100000},
                                    {"delay_probes", e.delay_probes, 0, 100000},
                                    {"step", e.step, 0.01, 10},
                                    {"seed", static_cast<int>(e.seed), 0, 1 << 30},
                                    {"area/x_min", e.area.x_min, -100, 100},
                                    {"area/x_max", e.area.x_max, -100, 100},
                                    {"area/y_min", e.area.y_min, -100, 100},
                                    {"area/y_max", e.area.y_max, -100, 100},
                                    {"area/margin", e.area.margin, 0, 10},
                                    {"return_pwm", e.return_pwm, 0, 65535},
                                    {"return_gain", e.return_gain, 0, 1e7},
                                    {"return_mode", e.return_mode},
                                    {"return_facing", e.return_facing, 0, 10},
                                    {"stale_timeout", d.stale_timeout, 0.01, 5},
                                    {"shutdown_when_done", d.shutdown_when_done},
                                    {"min_subscribers", d.min_subscribers, 0, 100},
                                });
  return table;
}

}  // namespace collect
}  // namespace prismbot
