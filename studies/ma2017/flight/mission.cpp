#include "mission.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "../../../core/errors.hpp"
#include "../../../core/rng.hpp"

namespace optbench::heli::flight {

namespace {
constexpr double deg = M_PI / 180.0;

double leg_duration(const Leg& leg, const Eigen::Vector3d& from, double yaw_before) {
  if (!leg.hover) {
    if (!(leg.speed > 0)) throw ConfigError("leg '" + leg.name + "': speed must be > 0");
    return (leg.target - from).norm() / leg.speed;
  }
  const double turn = std::abs(leg.yaw_deg * deg - yaw_before) / (leg.yaw_rate_deg * deg);
  if (!(leg.yaw_rate_deg > 0) || leg.hover_seconds < turn)
    throw ConfigError("leg '" + leg.name +
                      "': hover_seconds = " + std::to_string(leg.hover_seconds) +
                      " is shorter than the yaw turn (" + std::to_string(turn) + " s)");
  return leg.hover_seconds;
}

// Heading rotation body -> NED about the down axis (DEFINITION.md section 3, R(psi)).
Eigen::Matrix3d heading_rotation(double psi) {
  const double c = std::cos(psi), s = std::sin(psi);
  Eigen::Matrix3d r;
  r << c, -s, 0, s, c, 0, 0, 0, 1;
  return r;
}
}  // namespace

Leg move_leg(std::string name, const Eigen::Vector3d& target, double speed) {
  Leg l;
  l.name = std::move(name);
  l.target = target;
  l.speed = speed;
  return l;
}

Leg hover_leg(std::string name, double seconds, double yaw_deg, double yaw_rate_deg) {
  Leg l;
  l.name = std::move(name);
  l.hover = true;
  l.hover_seconds = seconds;
  l.yaw_deg = yaw_deg;
  l.yaw_rate_deg = yaw_rate_deg;
  return l;
}

Mission paper_mission() {
  Mission m;
  m.start = Eigen::Vector3d(0, 0, 0);  // A, on the ground
  m.legs = {hover_leg("hover A", 3, 0),          move_leg("take-off A", {0, 0, -10}, 1.0),
            move_leg("A-B", {20, 0, -10}, 2.0),  hover_leg("hover B", 8, 90),
            move_leg("B-C", {20, 20, -10}, 2.0), move_leg("C-D", {0, 20, -10}, 2.0),
            hover_leg("hover D", 8, 180),        move_leg("D-E", {0, 20, -5}, 1.0),
            hover_leg("hover E", 8, 270),        move_leg("E-F", {0, 0, -5}, 2.0),
            hover_leg("hover F", 10, 270)};
  return m;
}

double mission_duration(const Mission& mission) {
  Eigen::Vector3d at = mission.start;
  double yaw = mission.start_yaw_deg * deg, total = 0;
  for (const Leg& leg : mission.legs) {
    total += leg_duration(leg, at, yaw);
    if (leg.hover)
      yaw = leg.yaw_deg * deg;
    else
      at = leg.target;
  }
  return total;
}

Reference reference_at(const Mission& mission, double t) {
  Eigen::Vector3d at = mission.start;
  double yaw = mission.start_yaw_deg * deg, start = 0;
  for (std::size_t i = 0; i < mission.legs.size(); ++i) {
    const Leg& leg = mission.legs[i];
    const double duration = leg_duration(leg, at, yaw);
    const bool last = i + 1 == mission.legs.size();
    if (t < start + duration || last) {
      const double tau = std::clamp(t - start, 0.0, duration);
      Reference ref;
      ref.leg = static_cast<int>(i);
      if (leg.hover) {
        const double goal = leg.yaw_deg * deg;
        const double step = leg.yaw_rate_deg * deg * tau;
        ref.position = at;
        ref.yaw = goal >= yaw ? std::min(goal, yaw + step) : std::max(goal, yaw - step);
      } else {
        ref.position = duration > 0 ? at + (leg.target - at) * (tau / duration) : leg.target;
        ref.yaw = yaw;
      }
      return ref;
    }
    start += duration;
    if (leg.hover)
      yaw = leg.yaw_deg * deg;
    else
      at = leg.target;
  }
  return {mission.start, mission.start_yaw_deg * deg, 0};  // no legs
}

FlightState hover_trim(const Design& design, const Eigen::Vector3d& position, double yaw) {
  FlightState s;
  s.x(State::psi) = yaw;
  s.p = position;
  for (int j = 0; j < inner_states; ++j) s.x_hat(j) = s.x(inner_state_index[j]);
  // Zero inner command: K_x x_hat + K_i x_i = 0; zero outer command at rest:
  // F_p p + F_i x_p = 0.
  s.x_i = -design.K_i.partialPivLu().solve(design.K_x * s.x_hat);
  s.x_p = -design.F_gain.rightCols(3).partialPivLu().solve(design.F_gain.leftCols(3) * position);
  return s;
}

FlightLog fly(const Model& plant, const Design& design, const Mission& mission,
              const FlightConditions& conditions) {
  return fly(plant, design, mission, conditions,
             hover_trim(design, mission.start, mission.start_yaw_deg * deg));
}

FlightLog fly(const Model& plant, const Design& design, const Mission& mission,
              const FlightConditions& c, const FlightState& initial) {
  if (design.lqg.L.rows() != inner_states)
    throw ConfigError("fly: the design has no Kalman gain (rho must be > 0)");
  if (!(c.dt > 0 && c.dt <= 0.05))
    throw ConfigError("fly: dt = " + std::to_string(c.dt) + " must be in (0, 0.05]");
  if (!(c.gps_rate_hz > 0)) throw ConfigError("fly: gps_rate_hz must be > 0");
  const Matrix a = plant.a_matrix();
  const Matrix b = plant.b_matrix();
  // Gusts act through the aerodynamic velocity derivatives: the forces and
  // moments depend on the velocity relative to the air, x_vel - gust.
  const Matrix b_gust = -a.leftCols(3);
  const InnerPlant& ip = design.plant;

  // Observer, discretised exactly with its inputs [u_in; col; y_in] held.
  Matrix obs_in(inner_states, 7);
  obs_in << ip.B, ip.b_col, design.lqg.L;
  const control::DiscreteSystem observer =
      control::c2d_zoh(ip.A - design.lqg.L * ip.C, obs_in, c.dt);
  const Eigen::PartialPivLU<Matrix> g_a_lu(design.G_a);

  const double duration = mission_duration(mission);
  const auto steps = static_cast<int>(std::ceil(duration / c.dt));
  FlightLog log;
  log.columns = {"t",       "north", "east",   "down",   "north_ref", "east_ref", "down_ref",
                 "yaw_ref", "u",     "v",      "w",      "theta",     "phi",      "q",
                 "p",       "a_s",   "b_s",    "r",      "psi",       "col",      "lat",
                 "lon",     "ped",   "gust_u", "gust_v", "gust_w",    "leg"};
  log.data.resize(steps + 1, static_cast<Eigen::Index>(log.columns.size()));

  Rng rng(c.seed);
  FlightState s = initial;
  Eigen::Vector3d gps_p_noise = Eigen::Vector3d::Zero(), gps_v_noise = Eigen::Vector3d::Zero();
  double next_gps = 0.0;
  // Dryden-type first-order gust filters, exact discretisation (MIL-F-8785C
  // sec. 3.7.2 spectra with the first-order form for all three axes).
  const Eigen::Vector3d sigma_gust(c.turbulence_sigma_horizontal, c.turbulence_sigma_horizontal,
                                   c.turbulence_sigma_vertical);
  const Eigen::Vector3d length(c.turbulence_length_horizontal, c.turbulence_length_horizontal,
                               c.turbulence_length_vertical);
  Eigen::Vector3d decay, drive;
  for (int i = 0; i < 3; ++i) {
    decay(i) = std::exp(-c.turbulence_airspeed * c.dt / length(i));
    drive(i) = sigma_gust(i) * std::sqrt(1.0 - decay(i) * decay(i));
  }
  if (c.gust)
    for (int i = 0; i < 3; ++i) s.gust(i) = sigma_gust(i) * rng.normal();  // stationary start

  for (int k = 0; k <= steps; ++k) {
    const double t = k * c.dt;
    const Reference ref = reference_at(mission, t);

    // Measurements. GPS (position, NED velocity) is sample-and-hold at its rate.
    Eigen::Vector3d attitude_noise = Eigen::Vector3d::Zero();
    if (c.noise) {
      attitude_noise << c.attitude_sigma_deg * deg * rng.normal(),
          c.attitude_sigma_deg * deg * rng.normal(), c.heading_sigma_deg * deg * rng.normal();
      if (t >= next_gps - 1e-12) {
        for (int i = 0; i < 3; ++i) gps_p_noise(i) = c.gps_position_sigma * rng.normal();
        for (int i = 0; i < 3; ++i) gps_v_noise(i) = c.gps_velocity_sigma * rng.normal();
        next_gps += 1.0 / c.gps_rate_hz;
      }
    }
    const Eigen::Vector3d y_in =
        Eigen::Vector3d(s.x(State::phi), s.x(State::theta), s.x(State::psi)) + attitude_noise;
    const Eigen::Matrix3d rot = heading_rotation(s.x(State::psi));
    const Eigen::Vector3d v_ned = rot * s.x.head<3>();
    const Eigen::Vector3d p_meas = s.p + gps_p_noise;
    const Eigen::Vector3d v_meas = v_ned + gps_v_noise;

    // Outer LQI and conversion unit with the measured heading.
    Eigen::Matrix<double, 9, 1> x_outer;
    // Fixed-size segments, not the comma initializer: its dynamic-size
    // blocks let GCC 12 at -O3 with AVX-512 see an (unreachable) 8-double
    // load from a 3-vector and print -Warray-bounds.
    x_outer.head<3>() = p_meas;
    x_outer.segment<3>(3) = v_meas;
    x_outer.tail<3>() = s.x_p;
    const Eigen::Vector3d u_out = -design.F_gain * x_outer;
    const double conversion_heading = c.conversion_at_reference_heading ? ref.yaw : y_in(2);
    const Eigen::Vector3d u_tilde =
        g_a_lu.solve(heading_rotation(conversion_heading).transpose() * u_out);
    const Eigen::Vector3d att_ref(u_tilde(1), u_tilde(2), ref.yaw);
    const Eigen::Vector3d u_in = -design.K_x * s.x_hat - design.K_i * s.x_i;
    Eigen::Vector4d delta;
    delta << u_tilde(0), u_in;

    auto& row = log.data;
    row(k, 0) = t;
    row.block(k, 1, 1, 3) = s.p.transpose();
    row.block(k, 4, 1, 3) = ref.position.transpose();
    row(k, 7) = ref.yaw;
    row.block(k, 8, 1, 11) = s.x.transpose();
    row.block(k, 19, 1, 4) = delta.transpose();
    row.block(k, 23, 1, 3) = s.gust.transpose();
    row(k, 26) = ref.leg;
    if (k == steps) break;

    // Controller states.
    Eigen::Matrix<double, 7, 1> obs_u;
    obs_u << u_in, u_tilde(0), y_in;
    s.x_hat = observer.Phi * s.x_hat + observer.Gamma * obs_u;
    s.x_i += c.dt * (y_in - att_ref);
    s.x_p += c.dt * (p_meas - ref.position);

    // Plant and position: classical RK4 with delta and gust held over the step.
    const auto derivative = [&](const Eigen::Matrix<double, 14, 1>& z) {
      Eigen::Matrix<double, 14, 1> dz;
      dz.head<11>() = a * z.head<11>() + b * delta + b_gust * s.gust;
      const double kinematics_heading = c.kinematics_at_reference_heading ? ref.yaw : z(State::psi);
      dz.tail<3>() = heading_rotation(kinematics_heading) * z.head<3>();
      return dz;
    };
    Eigen::Matrix<double, 14, 1> z;
    z << s.x, s.p;
    const Eigen::Matrix<double, 14, 1> k1 = derivative(z);
    const Eigen::Matrix<double, 14, 1> k2 = derivative(z + 0.5 * c.dt * k1);
    const Eigen::Matrix<double, 14, 1> k3 = derivative(z + 0.5 * c.dt * k2);
    const Eigen::Matrix<double, 14, 1> k4 = derivative(z + c.dt * k3);
    z += c.dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    s.x = z.head<11>();
    s.p = z.tail<3>();
    if (c.gust)
      for (int i = 0; i < 3; ++i) s.gust(i) = decay(i) * s.gust(i) + drive(i) * rng.normal();
  }
  return log;
}

std::vector<LegError> leg_errors(const Mission& mission, const FlightLog& log) {
  std::vector<LegError> out(mission.legs.size());
  std::vector<double> sum(mission.legs.size(), 0.0), sum_h(mission.legs.size(), 0.0);
  std::vector<int> count(mission.legs.size(), 0);
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].name = mission.legs[i].name;
    out[i].start = std::numeric_limits<double>::infinity();
  }
  for (Eigen::Index k = 0; k < log.data.rows(); ++k) {
    const auto leg = static_cast<std::size_t>(log.data(k, 26));
    const double e = (log.data.block(k, 1, 1, 3) - log.data.block(k, 4, 1, 3)).norm();
    const double h = std::abs(log.data(k, 18) - log.data(k, 7)) / deg;
    LegError& le = out[leg];
    le.start = std::min(le.start, log.data(k, 0));
    le.end = std::max(le.end, log.data(k, 0));
    le.max = std::max(le.max, e);
    le.heading_max_deg = std::max(le.heading_max_deg, h);
    sum[leg] += e * e;
    sum_h[leg] += h * h;
    ++count[leg];
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (count[i] == 0) continue;
    out[i].rms = std::sqrt(sum[i] / count[i]);
    out[i].heading_rms_deg = std::sqrt(sum_h[i] / count[i]);
  }
  return out;
}

}  // namespace optbench::heli::flight
