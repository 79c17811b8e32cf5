cmake_minimum_required(VERSION 3.16)
project(prismbot)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

set(PRISMBOT_ROS_DEPS roscpp roslib nodelet pluginlib std_msgs geometry_msgs nav_msgs
    visualization_msgs diagnostic_msgs rosgraph_msgs tf2_ros tf2_msgs rosbag_storage
    dynamic_reconfigure diagnostic_updater sensor_msgs)
find_package(catkin REQUIRED COMPONENTS ${PRISMBOT_ROS_DEPS} message_generation)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBUSB REQUIRED libusb-1.0)

# Before generate_messages: src/prismbot and the generated messages share one Python package.
catkin_python_setup()
add_message_files(FILES ExcitationStep.msg LogValues.msg MotorCommand.msg PlannerAnswer.msg
  RadioLink.msg Tracking.msg)
generate_messages(DEPENDENCIES std_msgs)
# What a user retunes live: the baseline's gains, the MDP's cost weights.
generate_dynamic_reconfigure_options(cfg/DiffDrive.cfg cfg/Mdp.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES prismbot_common prismbot_sim_core prismbot_planner_core prismbot_collect_core
    prismbot_control_core prismbot_radio_core prismbot_mocap_core prismbot_estimation_core
  CATKIN_DEPENDS ${PRISMBOT_ROS_DEPS} message_runtime
  DEPENDS EIGEN3
)

# The thesis' measurements (data/thesis) and the real Motive captures the tests
# decode (test/data), both in the repository.
get_filename_component(PRISMBOT_REAL_SOURCE_DIR "${PROJECT_SOURCE_DIR}" REALPATH)
set(PRISMBOT_DATA_DIR "${PRISMBOT_REAL_SOURCE_DIR}/data")
set(PRISMBOT_TESTDATA_DIR "${PRISMBOT_REAL_SOURCE_DIR}/test/data")

set(PRISMBOT_WARNINGS -Wall -Wextra -Werror)
include_directories(include)
include_directories(SYSTEM ${EIGEN3_INCLUDE_DIR})

# --- ROS-free cores: Eigen, yaml-cpp and the standard library only ----------
# Layers: common <- sim, planner, collect, radio, mocap; planner <- control;
# control, sim <- eval. Nothing includes a layer above its own.
add_library(prismbot_common src/common/yaml_fields.cpp src/common/param_table.cpp
                            src/common/robot_description.cpp src/common/level_interpolation.cpp
  src/common/share_dir.cpp src/common/command_line.cpp src/common/home_dir.cpp)
target_link_libraries(prismbot_common yaml-cpp)
# The source tree: where a program run from the devel space finds config/ and data/.
target_compile_definitions(prismbot_common PRIVATE PRISMBOT_SOURCE_DIR="${PRISMBOT_REAL_SOURCE_DIR}")

add_library(prismbot_sim_core
  src/sim/motion_table.cpp
  src/sim/plant_config.cpp
  src/sim/plant_solver.cpp
  src/sim/solved_plant_cache.cpp
  src/sim/plant_family.cpp
  src/sim/prism_plant.cpp
  src/sim/robot_senses.cpp
  src/sim/sim_rig.cpp
  src/sim/sim_bot_params.cpp
  src/sim/fleet_sim_params.cpp
  src/sim/contacts.cpp
  src/sim/fleet_sim.cpp)
target_link_libraries(prismbot_sim_core prismbot_common)

# The MDP engine: learned motion models, the planning grid and its solver.
add_library(prismbot_planner_core
  src/planner/motion_model.cpp
  src/planner/mdp_grid.cpp
  src/planner/grid_kernels.cpp
  src/planner/grid_solver.cpp
  src/planner/two_scale_solver.cpp
  src/planner/online_steps.cpp
  src/planner/session_model.cpp
  src/planner/body_calibration.cpp
  src/planner/action_selection.cpp
  src/planner/between_levels.cpp)
target_link_libraries(prismbot_planner_core prismbot_common)
# The planner's inner loops (src/planner/grid_kernels.cpp: plain loops on
# floats, no Eigen, no templates shared with other files) are compiled for this
# machine's vector units: a catkin workspace is built where it runs.
option(PRISMBOT_NATIVE_ARCH "compile the planner's kernels for this CPU (-march=native)" ON)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native PRISMBOT_HAS_MARCH_NATIVE)
if(PRISMBOT_NATIVE_ARCH AND PRISMBOT_HAS_MARCH_NATIVE)
  set_source_files_properties(src/planner/grid_kernels.cpp PROPERTIES COMPILE_OPTIONS
    "-march=native;-O3")
endif()

# System identification: the excitation schedule the collector runs.
add_library(prismbot_collect_core src/collect/excitation_schedule.cpp src/collect/collector_params.cpp
                                  src/collect/command_list.cpp)
target_link_libraries(prismbot_collect_core prismbot_common)

# Path following: paths, tracking, the strategies (diff drive; the MDP adapter on the planner).
add_library(prismbot_control_core
  src/control/path.cpp
  src/control/tracking.cpp
  src/control/diff_drive.cpp
  src/control/path_follower.cpp
  src/control/strategy_factory.cpp
  src/control/mdp_decision.cpp
  src/control/mdp_strategy.cpp
  src/control/async_strategy.cpp
  src/control/yielding.cpp
  src/control/controller_params.cpp)
target_link_libraries(prismbot_control_core prismbot_planner_core prismbot_common Threads::Threads)

# The robot's pose now: motion capture, gyro and the learned step fused (Eigen and std only).
add_library(prismbot_estimation_core src/estimation/pose_estimator.cpp
  src/estimation/estimator_params.cpp src/estimation/model_motion.cpp)
target_link_libraries(prismbot_estimation_core prismbot_planner_core prismbot_common)

# The radio: protocol, dongle and link logic without libusb; libusb lives in
# prismbot_radio_usb alone, and its headers stay private to that library.
add_library(prismbot_radio_core
  src/radio/crtp.cpp
  src/radio/crtp_log.cpp
  src/radio/log_client.cpp
  src/radio/radio_config.cpp
  src/radio/crazyradio.cpp
  src/radio/shared_dongle.cpp
  src/radio/robot_link.cpp
  src/radio/usb_transport.cpp
  src/radio/radio_params.cpp
  src/radio/send_pacer.cpp)
target_link_libraries(prismbot_radio_core prismbot_common Threads::Threads)
add_library(prismbot_radio_usb src/radio/libusb_transport.cpp)
target_include_directories(prismbot_radio_usb SYSTEM PRIVATE ${LIBUSB_INCLUDE_DIRS})
target_link_libraries(prismbot_radio_usb prismbot_radio_core ${LIBUSB_LIBRARIES})

# Motion capture: NatNet and VRPN wire formats and clients, no ROS.
add_library(prismbot_mocap_core
  src/mocap/natnet_parse.cpp
  src/mocap/natnet_encode.cpp
  src/mocap/pcapng.cpp
  src/mocap/net.cpp
  src/mocap/body_pose.cpp
  src/mocap/natnet_client.cpp
  src/mocap/vrpn.cpp
  src/mocap/vrpn_client.cpp
  src/mocap/body_map.cpp
  src/mocap/latency_stats.cpp
  src/mocap/mocap_params.cpp
  src/mocap/rig_frames.cpp)
target_link_libraries(prismbot_mocap_core prismbot_common Threads::Threads)

# The evaluator: closed-loop episodes of a strategy on the simulated robot.
add_library(prismbot_eval_core
  src/eval/episode.cpp
  src/eval/calibration.cpp
  src/eval/batch.cpp
  src/eval/trajectory.cpp
  src/eval/eval_options.cpp
  src/eval/charged_planner.cpp
  src/eval/planner_bench.cpp
  src/eval/fleet_run.cpp
  src/eval/occlusions.cpp)
target_link_libraries(prismbot_eval_core prismbot_sim_core prismbot_control_core
  prismbot_estimation_core Threads::Threads
  nlohmann_json::nlohmann_json)

# --- nodelets: the thin ROS wrappers ------------------------------------------
add_library(prismbot_ros_util src/common/ros_params.cpp src/common/ros_diagnostics.cpp
                              src/common/ros_robot.cpp src/common/ros_senses.cpp)
target_link_libraries(prismbot_ros_util prismbot_common ${catkin_LIBRARIES})
add_dependencies(prismbot_ros_util ${PROJECT_NAME}_generate_messages_cpp)  # ros_senses: LogValues

set(PRISMBOT_NODELETS)
# prismbot_nodelet(<library> <source> <core libraries...>)
function(prismbot_nodelet name source)
  add_library(${name} ${source})
  target_link_libraries(${name} ${ARGN} prismbot_ros_util ${catkin_LIBRARIES})
  add_dependencies(${name} ${PROJECT_NAME}_generate_messages_cpp ${PROJECT_NAME}_gencfg)
  set(PRISMBOT_NODELETS ${PRISMBOT_NODELETS} ${name} PARENT_SCOPE)
endfunction()
prismbot_nodelet(prismbot_sim_nodelet src/sim/sim_bot_nodelet.cpp prismbot_sim_core)
prismbot_nodelet(prismbot_fleet_sim_nodelet src/sim/fleet_sim_nodelet.cpp prismbot_sim_core)
prismbot_nodelet(prismbot_controller_nodelet src/control/controller_nodelet.cpp prismbot_control_core)
target_sources(prismbot_controller_nodelet PRIVATE src/control/ros_live_tuning.cpp)
prismbot_nodelet(prismbot_collector_nodelet src/collect/collector_nodelet.cpp prismbot_collect_core)
# The radio's parameters from rosparam, and a manager's zeros first (fleet_manager).
add_library(prismbot_radio_ros src/radio/ros_radio_params.cpp src/radio/zeros_first.cpp)
target_link_libraries(prismbot_radio_ros prismbot_radio_usb prismbot_radio_core prismbot_ros_util
  ${catkin_LIBRARIES})
prismbot_nodelet(prismbot_radio_nodelet src/radio/radio_nodelet.cpp prismbot_radio_ros
  prismbot_radio_usb prismbot_radio_core)
prismbot_nodelet(prismbot_mocap_nodelet src/mocap/mocap_nodelet.cpp prismbot_mocap_core)
prismbot_nodelet(prismbot_estimator_nodelet src/estimation/estimator_nodelet.cpp
  prismbot_estimation_core prismbot_planner_core)

# --- every command-line program, from src/programs/ -----------------------------
set(PRISMBOT_PROGRAMS)
# A standalone node: a nodelet::Loader shim around one nodelet, so node and nodelet cannot drift.
# prismbot_node(<executable> <default node name> <nodelet type>)
function(prismbot_node name node_name nodelet_type)
  add_executable(${name} src/programs/nodelet_shim.cpp)
  target_compile_definitions(${name} PRIVATE PRISMBOT_NODELET_TYPE="${nodelet_type}"
    PRISMBOT_NODE_NAME="${node_name}")
  target_link_libraries(${name} ${catkin_LIBRARIES})
  target_include_directories(${name} SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  set(PRISMBOT_PROGRAMS ${PRISMBOT_PROGRAMS} ${name} PARENT_SCOPE)
endfunction()
# A program of its own: src/programs/<name>.cpp linked with the given libraries.
function(prismbot_program name)
  add_executable(${name} src/programs/${name}.cpp)
  target_link_libraries(${name} ${ARGN})
  set(PRISMBOT_PROGRAMS ${PRISMBOT_PROGRAMS} ${name} PARENT_SCOPE)
endfunction()
prismbot_node(collector_node collector prismbot/Collector)
prismbot_node(sim_bot_node sim_bot prismbot/SimBot)
prismbot_node(controller_node controller prismbot/Controller)
prismbot_node(radio_node radio prismbot/Radio)
prismbot_node(mocap_node mocap prismbot/Mocap)
prismbot_node(estimator_node estimator prismbot/Estimator)
# The fleet's manager: zeros first to its radios' robots, then loads the nodelets its
# private `nodelets` list names.
add_executable(fleet_manager src/programs/fleet_manager.cpp)
target_link_libraries(fleet_manager prismbot_radio_ros ${catkin_LIBRARIES})
target_include_directories(fleet_manager SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
set(PRISMBOT_PROGRAMS ${PRISMBOT_PROGRAMS} fleet_manager)
prismbot_program(prismbot_eval prismbot_eval_core)
prismbot_program(prismbot_calibrate_body prismbot_eval_core)
prismbot_program(prismbot_tune_diff_drive prismbot_eval_core)
prismbot_program(prismbot_bench_mdp prismbot_eval_core)
prismbot_program(prismbot_fleet_run prismbot_eval_core)
prismbot_program(prismbot_model_predict prismbot_planner_core)
prismbot_program(prismbot_solve_plant prismbot_sim_core)
prismbot_program(prismbot_rig_plant prismbot_sim_core prismbot_mocap_core)
prismbot_program(prismbot_sim_collect prismbot_eval_core prismbot_collect_core ${catkin_LIBRARIES})
target_include_directories(prismbot_sim_collect SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
add_dependencies(prismbot_sim_collect ${PROJECT_NAME}_generate_messages_cpp)
foreach(tool natnet_dump natnet_test_server vrpn_test_server bench_mocap)
  prismbot_program(${tool} prismbot_mocap_core)
endforeach()
target_compile_definitions(bench_mocap PRIVATE PRISMBOT_TESTDATA_DIR="${PRISMBOT_TESTDATA_DIR}")

set(PRISMBOT_CORES prismbot_common prismbot_sim_core prismbot_planner_core prismbot_collect_core
  prismbot_control_core prismbot_radio_core prismbot_radio_usb prismbot_mocap_core prismbot_eval_core
  prismbot_estimation_core)
foreach(target prismbot_ros_util prismbot_radio_ros ${PRISMBOT_NODELETS})
  target_include_directories(${target} SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
endforeach()
foreach(target ${PRISMBOT_CORES} prismbot_ros_util prismbot_radio_ros ${PRISMBOT_NODELETS} ${PRISMBOT_PROGRAMS})
  target_compile_options(${target} PRIVATE ${PRISMBOT_WARNINGS})
endforeach()

install(TARGETS ${PRISMBOT_CORES} prismbot_ros_util prismbot_radio_ros ${PRISMBOT_NODELETS}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(TARGETS ${PRISMBOT_PROGRAMS} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/prismbot/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch udev data cfg DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES LICENSE DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelets.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# The emulated Crazyradio's sysfs description, for scripts/rig.
install(FILES test/umockdev/crazyradio.umockdev
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/test/umockdev)
# Every script: a thin entry point to src/prismbot/<name>.py.
catkin_install_python(PROGRAMS scripts/active_design scripts/bench_mdp_numpy scripts/bench_radio scripts/damage_report
  scripts/crossing_experiment scripts/rig scripts/evaluate_run scripts/fit_models scripts/fleet_check scripts/fleet_experiment scripts/fleet_launch scripts/fit_plant scripts/radio_failures scripts/slider_sim
  scripts/mdp_floor scripts/session_experiment scripts/occlusion_experiment scripts/design_robot scripts/design_loop scripts/calibrate_body scripts/plot_session scripts/morphology_report scripts/plant_from_placement scripts/plot_trajectories scripts/thesis_table
  scripts/tracking_monitor scripts/trajectory_error scripts/tune_mdp scripts/validate_plant scripts/data_budget
  scripts/twin_recovery
  scripts/twin_interval
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# --- tests -------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  set(PRISMBOT_TEST_DEFS PRISMBOT_DATA_DIR="${PRISMBOT_DATA_DIR}"
    PRISMBOT_TESTDATA_DIR="${PRISMBOT_TESTDATA_DIR}"
      PRISMBOT_CONFIG_DIR="${PRISMBOT_REAL_SOURCE_DIR}/config"
      PRISMBOT_TEST_DIR="${PRISMBOT_REAL_SOURCE_DIR}/test")
  catkin_add_gtest(test_sim_core
    test/gtest/gtest_main.cpp
    test/gtest/test_motion_table.cpp
    test/gtest/test_plant_reproduces_table.cpp
    test/gtest/test_plant_effects.cpp
    test/gtest/test_robot_senses.cpp
    test/gtest/test_plant_config.cpp
    test/gtest/test_plant_solver.cpp
    test/gtest/test_contacts.cpp)
  target_link_libraries(test_sim_core prismbot_sim_core)
  catkin_add_gtest(test_planner_core
    test/gtest/gtest_main.cpp
    test/gtest/mdp_solver.cpp
    test/gtest/test_motion_model.cpp
    test/gtest/test_mdp_solver.cpp
    test/gtest/test_grid_solver.cpp
    test/gtest/test_two_scale_solver.cpp
    test/gtest/test_online_steps.cpp
    test/gtest/test_session_model.cpp
    test/gtest/test_action_selection.cpp)
  target_link_libraries(test_planner_core prismbot_planner_core)
  catkin_add_gtest(test_control_core
    test/gtest/gtest_main.cpp
    test/gtest/test_path.cpp
    test/gtest/test_tracking.cpp
    test/gtest/test_diff_drive.cpp
    test/gtest/test_path_follower.cpp
    test/gtest/test_mdp_strategy.cpp
    test/gtest/test_async_strategy.cpp
    test/gtest/test_robot_description.cpp
    test/gtest/test_travel_direction.cpp
    test/gtest/test_between_levels.cpp
    test/gtest/test_yielding.cpp)
  target_link_libraries(test_control_core prismbot_control_core)
  # Each nodelet's parameter table against its documented yaml in config/.
  catkin_add_gtest(test_param_defaults test/gtest/gtest_main.cpp test/gtest/test_param_defaults.cpp)
  target_link_libraries(test_param_defaults prismbot_sim_core prismbot_collect_core
    prismbot_control_core prismbot_radio_core prismbot_mocap_core prismbot_estimation_core)
  catkin_add_gtest(test_eval test/gtest/gtest_main.cpp test/gtest/test_eval.cpp
    test/gtest/test_charged_planner.cpp
    test/gtest/test_session_eval.cpp test/gtest/test_occlusion_eval.cpp)
  target_link_libraries(test_eval prismbot_eval_core)
  catkin_add_gtest(test_mocap test/gtest/gtest_main.cpp test/gtest/test_natnet_captures.cpp
    test/gtest/test_natnet_versions.cpp
    test/gtest/test_natnet_session.cpp
    test/gtest/test_pose_stream_stats.cpp
    test/gtest/test_natnet_foreign.cpp
    test/gtest/test_rig_frames.cpp
    test/gtest/test_body_map.cpp)
  target_link_libraries(test_mocap prismbot_mocap_core)
  catkin_add_gtest(test_estimation test/gtest/gtest_main.cpp test/gtest/test_pose_estimator.cpp)
  target_link_libraries(test_estimation prismbot_estimation_core)
  catkin_add_gtest(test_radio test/gtest/gtest_main.cpp test/gtest/test_radio.cpp
    test/gtest/test_crtp_log.cpp)
  catkin_add_gtest(test_collect test/gtest/gtest_main.cpp test/gtest/test_excitation_schedule.cpp)
  target_link_libraries(test_collect prismbot_collect_core)
  target_link_libraries(test_radio prismbot_radio_core)
  foreach(t test_sim_core test_planner_core test_control_core test_param_defaults test_eval test_radio
      test_mocap test_collect test_estimation)
    target_compile_definitions(${t} PRIVATE ${PRISMBOT_TEST_DEFS})
    target_compile_options(${t} PRIVATE ${PRISMBOT_WARNINGS})
  endforeach()

  add_rostest(test/rostest/sim_baseline_lap.test)
  add_rostest(test/rostest/stale_pose_stops.test)
  add_rostest(test/rostest/bad_parameter.test)
  add_rostest(test/rostest/rviz_loads.test)
  add_rostest(test/rostest/shutdown_stops.test)
  add_rostest(test/rostest/collect_run.test)
  add_rostest(test/rostest/mdp_lap.test)
  add_rostest(test/rostest/live_tuning.test)
  add_rostest(test/rostest/live_tuning_mdp.test)
  add_rostest(test/rostest/lockstep.test)
  add_rostest(test/rostest/radio_emulated.test)
  add_rostest(test/rostest/radio_fleet.test)
  add_rostest(test/rostest/zeros_first.test)
  add_rostest(test/rostest/rig_lap.test)
  add_rostest(test/rostest/rig_faults.test)
  add_rostest(test/rostest/rig_collect.test)
  add_rostest(test/rostest/rig_fleet.test)
  add_rostest(test/rostest/fleet_sim.test)
  add_rostest(test/rostest/mocap_loopback.test)
  add_rostest(test/rostest/hardware_launch.test)
  add_rostest(test/rostest/estimator_sim.test)
  add_rostest(test/rostest/estimator_drives.test)
endif()
