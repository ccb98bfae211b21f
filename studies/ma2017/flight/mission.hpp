#pragma once
// The flight test of the paper's section 4.2 (Figs. 11-13) in simulation:
// take off from A, fly a path with right turns, hover at B, D and E with yaw
// references, end hovering at F for 10 s. The paper gives no coordinates;
// ours are in paper_mission() and README.md. The helicopter is the linear
// body model (DEFINITION.md section 1) with exact heading kinematics, flown by the
// full observer-based LQG/LTR inner controller, the outer LQI and the
// conversion unit with R(psi), all sampled at 1/dt with zero-order hold.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "../../../problems/helicopter/design.hpp"

namespace optbench::heli::flight {

using control::Matrix;

// One leg of the reference: either a straight move at constant speed from
// the previous leg's end point to `target` (yaw held), or a hover at the
// previous point for `hover_seconds` while yaw turns to `yaw_deg` at
// `yaw_rate_deg` per second.
struct Leg {
  std::string name;
  bool hover = false;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  // NED, m (moves only)
  double speed = 2.0;                                // m/s (moves only)
  double hover_seconds = 0.0;
  double yaw_deg = 0.0;  // heading reached during the hover
  double yaw_rate_deg = 30.0;
};
// A move to `target` at `speed`, and a hover of `seconds` turning to `yaw_deg`.
Leg move_leg(std::string name, const Eigen::Vector3d& target, double speed);
Leg hover_leg(std::string name, double seconds, double yaw_deg, double yaw_rate_deg = 30.0);

struct Mission {
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  double start_yaw_deg = 0.0;
  std::vector<Leg> legs;
};
// A -> climb 10 m -> B (20 m north) hover, yaw 90 deg -> C (20 m east) ->
// D (20 m south) hover, yaw 180 deg -> E (5 m up) hover, yaw 270 deg -> F
// (20 m west, above A) hover 10 s. Every turn in plan view is to the right.
Mission paper_mission();

struct Reference {
  Eigen::Vector3d position;
  double yaw = 0.0;  // rad
  int leg = 0;
};
Reference reference_at(const Mission& mission, double t);
double mission_duration(const Mission& mission);

// Sensor noise and turbulence. Defaults and their sources are in mission.cpp.
struct FlightConditions {
  double dt = 0.01;                 // s, controller and simulation step
  double gps_position_sigma = 1.0;  // m per axis (paper: GPS "1 m accuracy")
  double gps_velocity_sigma = 0.1;  // m/s per axis
  double gps_rate_hz = 18.0;        // paper's GPS update rate
  double attitude_sigma_deg = 0.5;  // roll and pitch, white at 1/dt
  double heading_sigma_deg = 1.0;
  double turbulence_sigma_horizontal = 1.46;   // m/s, u and v gust components
  double turbulence_sigma_vertical = 0.77;     // m/s
  double turbulence_length_horizontal = 67.0;  // m
  double turbulence_length_vertical = 10.0;    // m
  double turbulence_airspeed = 5.0;            // m/s, frozen-field transport speed
  std::uint64_t seed = 1;
  bool noise = true;
  bool gust = true;
  // Diagnostics: replace the heading rotation R(psi) by its linearisation
  // about hover at the reference heading, R(psi_r), in the position
  // kinematics (p' = R(psi_r) v instead of R(psi) v) and/or in the
  // conversion unit (R(psi_r)' u_out instead of R(psi_meas)' u_out). With
  // both set the flown loop is linear time-varying only through psi_r.
  bool kinematics_at_reference_heading = false;
  bool conversion_at_reference_heading = false;
};

// Initial hover trim: plant at rest at `position` with heading `yaw`, the
// observer at the true state and the integrators at the values that make
// every command zero, so that with no noise and no gust it stays there.
struct FlightState {
  Eigen::Matrix<double, 11, 1> x = Eigen::Matrix<double, 11, 1>::Zero();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 8, 1> x_hat = Eigen::Matrix<double, 8, 1>::Zero();
  Eigen::Vector3d x_i = Eigen::Vector3d::Zero();
  Eigen::Vector3d x_p = Eigen::Vector3d::Zero();
  Eigen::Vector3d gust = Eigen::Vector3d::Zero();  // body-axis gust velocity, m/s
};
FlightState hover_trim(const Design& design, const Eigen::Vector3d& position, double yaw);

// Time history, one row per sample t_k = k dt, columns in flight_columns.
struct FlightLog {
  std::vector<std::string> columns;
  Matrix data;
};
// Flies `plant` (A 11x11, B 11x4, usually the design's own model) with the
// design's LQG/LTR controller (design.lqg.L required) from `initial`.
FlightLog fly(const Model& plant, const Design& design, const Mission& mission,
              const FlightConditions& conditions, const FlightState& initial);
FlightLog fly(const Model& plant, const Design& design, const Mission& mission,
              const FlightConditions& conditions);  // from hover trim at the start

// Per-leg tracking error ||p - P_ref|| (3D, m) and heading error |psi - psi_r|.
struct LegError {
  std::string name;
  double start = 0, end = 0;
  double rms = 0, max = 0;
  double heading_rms_deg = 0, heading_max_deg = 0;
};
std::vector<LegError> leg_errors(const Mission& mission, const FlightLog& log);

}  // namespace optbench::heli::flight
