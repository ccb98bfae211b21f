#pragma once
// Objectives the fitness F of DEFINITION.md section 5 does not see, as
// options of the "helicopter" problem:
//
// - Noise sensitivity: the H2 norm from the flight's measurement noise (GPS
//   position and velocity, AHRS roll/pitch and heading, at the levels of the
//   study's flight simulation) to the rotor inputs delta = [col lat lon ped]
//   and the attitude [phi theta psi], on the 20-state hover closed loop at
//   psi = 0 that F is computed on. The controller reads the measured states
//   p (3), v = [u v w] (3) and phi, theta, psi; noise on a measured state
//   enters wherever the controller reads that state, so the noise input
//   matrix is the controller's part of A_closed, (A_closed - A_open) E_meas.
//   The loop is discretised by zero-order hold at dt (noise is held over a
//   controller step, as in the flight simulation) and
//       H2^2 = trace(C P C' + D W D'),  P = Phi P Phi' + Gam W Gam',
//   the discrete-time H2 norm via the controllability Gramian (Zhou, Doyle &
//   Glover, Robust and Optimal Control, 1996, sec. 4.4; the discrete form
//   e.g. Chen & Francis, Optimal Sampled-Data Control Systems, 1995). The
//   Stein equation is solved by Smith's doubling iteration (Smith 1968, SIAM
//   J. Appl. Math. 16:198-201). W is the per-step noise variance: sigma^2 for
//   the AHRS (white at 1/dt); for the GPS, held at its own rate f_gps,
//   sigma^2 / (f_gps dt), which gives the held sequence's low-frequency power
//   spectral density sigma^2 / f_gps. The result is the RMS (rad) of
//   ||[delta; phi; theta; psi]|| under that noise. It is a proxy of the flown
//   LQG/LTR loop: the Kalman filter of the flown inner loop is not included
//   (state feedback reads phi, theta, psi directly).
// - Stability margins: loop-at-a-time gain and phase margins at each plant
//   input (one channel broken, the others closed; controller_export's
//   scalar_margins, Skogestad & Postlethwaite, Multivariable Feedback
//   Control, 2005, sec. 2.4 and 9.1; the loop-at-a-time caveat in Seiler,
//   Packard & Gahinet 2020, "An introduction to disk margins", IEEE Control
//   Systems 40(5):78-95). Requirements below a threshold (e.g. 6 dB /
//   45 deg) add a penalty proportional to the relative shortfall. The
//   balanced disk margin of each loop-at-a-time channel (same paper; its
//   disk gain margin in dB, symmetric for skew 0) can be required as well.
//   All four channels come from one Hessenberg reduction of the closed loop
//   (control/margins.hpp), on a log grid plus the closed-loop modes'
//   natural frequencies, crossings and peaks refined.
// - Heading hold: F's step experiments keep the heading reference at 0, so
//   it never sees the heading loop, and its optimum gives heading regulation
//   up (z3 on the lower box edge). In the mission's yaw turns such a design
//   lets |psi - psi_r| reach hundreds of degrees, outside the psi = psi_r
//   linearisation the loop is designed and checked on, where the rotated
//   position loop loses stability (studies/ma2017/tests/
//   heading_divergence_test.cpp). The heading-turn requirement asks that the
//   linear 20-state loop, ZOH at dt, keeps |psi - psi_r| below a bound in
//   the mission's turn (a 90 deg ramp at 30 deg/s, then held; psi_r enters
//   only the heading integrator, x_i3' = psi - psi_r), with the same
//   relative-shortfall penalty.
#include <vector>

#include "../../control/margins.hpp"
#include "design.hpp"

namespace optbench::heli {

// Noise levels (the defaults are the flight simulation's FlightConditions).
struct NoiseLevels {
  double dt = 0.01;                 // s, controller step
  double gps_position_sigma = 1.0;  // m per axis
  double gps_velocity_sigma = 0.1;  // m/s per axis
  double gps_rate_hz = 18.0;
  double attitude_sigma_deg = 0.5;  // roll, pitch
  double heading_sigma_deg = 1.0;
};

// The heading-turn experiment (defaults: the paper mission's yaw turns).
struct HeadingTurn {
  double angle_deg = 90.0;
  double rate_deg_s = 30.0;
  double hold_s = 5.0;  // after the ramp
  double dt = 0.01;
};

struct RobustObjectiveOptions {
  double noise_weight = 0.0;           // f + noise_weight * H2 (0: off)
  double min_gain_margin_db = 0.0;     // 0: off
  double min_phase_margin_deg = 0.0;   // 0: off
  double min_disk_margin_db = 0.0;     // balanced disk gain margin, dB; 0: off
  double max_heading_error_deg = 0.0;  // heading-turn requirement; 0: off
  double margin_penalty = 100.0;       // per unit of relative shortfall
  int margin_points = 60;              // log-frequency grid 1e-2..1e3 rad/s (+ mode frequencies)
  NoiseLevels noise{};
  HeadingTurn turn{};
  [[nodiscard]] bool margins_active() const {
    return min_gain_margin_db > 0 || min_phase_margin_deg > 0 || min_disk_margin_db > 0;
  }
  [[nodiscard]] bool active() const {
    return noise_weight > 0 || margins_active() || max_heading_error_deg > 0;
  }
};

// Columns: noise on north, east, down, u, v, w, phi, theta, psi (20 x 9).
control::Matrix noise_input_matrix(const Model& model, const Design& design);

// The H2 norm described above; +inf if the design failed or is unstable.
double noise_h2(const Model& model, const Design& design, const NoiseLevels& noise = {});

struct PlantInputMargins {
  double gain_margin_db = 0;         // smallest over the 4 inputs, both directions
  double phase_margin_deg = 0;       // smallest over the 4 inputs
  double disk_alpha = 0;             // smallest balanced disk margin over the 4 inputs
  double disk_gain_margin_db = 0;    // its disk gain margin, +-dB
  double disk_phase_margin_deg = 0;  // its disk phase margin, +-deg
};
// Loop-at-a-time margins of each plant input col, lat, lon, ped (the
// 20-state state-feedback loop), on `points` log-spaced frequencies in
// [1e-2, 1e3] rad/s plus the closed-loop modes' natural frequencies.
std::vector<control::LoopMargins> plant_input_loop_margins(const Model& model, const Design& design,
                                                           int points = 60, double log10_lo = -2,
                                                           double log10_hi = 3);
PlantInputMargins plant_input_margins(const Model& model, const Design& design, int points = 60);

// Largest |psi - psi_r| (deg) of the linear closed loop in the turn; +inf if
// the design failed or is unstable.
double heading_turn_error_deg(const Design& design, const HeadingTurn& turn = {});

struct RobustTerms {
  double h2 = 0, margin_shortfall = 0;
  PlantInputMargins margins{};
  double heading_error_deg = 0, heading_shortfall = 0;
  double added = 0;  // what is added to F
};
// What the options add to F for a design with a stable loop (the design is
// recomputed from the weights); 0 when the options are off.
RobustTerms robust_terms(const Model& model, const Weights& weights,
                         const RobustObjectiveOptions& options);

}  // namespace optbench::heli
