#include "generator.hpp"

#include <cmath>
#include <complex>
#include <deque>
#include <numbers>
#include <sstream>

#include <Eigen/Cholesky>

#include "../../control/control.hpp"
#include "../../core/errors.hpp"
#include "../../core/rng.hpp"
#include "discretise.hpp"

namespace optbench::sysid {

namespace {

using heli::input_count;
using heli::state_count;

// Measured channel -> plant state.
constexpr int state_of_measured[9] = {heli::u,   heli::v, heli::w, heli::phi, heli::theta,
                                      heli::psi, heli::p, heli::q, heli::r};

// Discrete-time LQR gain by iterating the Riccati difference equation to its
// fixed point (Franklin, Powell & Workman 1998, section 9.2; Bertsekas,
// Dynamic Programming, vol. 1, 4.1): u = -K x minimises sum x'Qx + u'Ru.
Eigen::MatrixXd discrete_lqr(const Eigen::MatrixXd& phi, const Eigen::MatrixXd& gamma,
                             const Eigen::MatrixXd& q, const Eigen::MatrixXd& r) {
  Eigen::MatrixXd p = q;
  for (int it = 0; it < 200000; ++it) {
    const Eigen::MatrixXd s = r + gamma.transpose() * p * gamma;
    const Eigen::MatrixXd k = s.ldlt().solve(gamma.transpose() * p * phi);
    const Eigen::MatrixXd next = q + phi.transpose() * p * (phi - gamma * k);
    const double change = (next - p).norm();
    p = 0.5 * (next + next.transpose());
    if (!p.allFinite()) break;
    if (change <= 1e-10 * (1.0 + p.norm()))
      return (r + gamma.transpose() * p * gamma).ldlt().solve(gamma.transpose() * p * phi);
  }
  throw NumericalError("generator: the pilot's Riccati iteration did not converge");
}

// Spectral radius of the plant under the delayed, flapping-blind feedback:
// state [x_k, m_{k-1}, ..., m_{k-d}] where m are the measured states.
double closed_loop_radius(const Eigen::MatrixXd& phi, const Eigen::MatrixXd& gamma,
                          const Eigen::MatrixXd& k_meas, int delay) {
  const Eigen::Index n = phi.rows(), m = k_meas.cols();
  const Eigen::Index size = n + m * delay;
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(m, n);
  for (int i = 0; i < 9; ++i) c(i, state_of_measured[i]) = 1.0;
  Eigen::MatrixXd big = Eigen::MatrixXd::Zero(size, size);
  big.topLeftCorner(n, n) = phi;
  if (delay == 0) {
    big.topLeftCorner(n, n) -= gamma * k_meas * c;
  } else {
    big.block(0, n + m * (delay - 1), n, m) = -gamma * k_meas;
    big.block(n, 0, m, n) = c;
    for (int j = 1; j < delay; ++j)
      big.block(n + m * j, n + m * (j - 1), m, m) = Eigen::MatrixXd::Identity(m, m);
  }
  // The control library's eigenvalues (Eigen's EigenSolver, compiled there once).
  return control::eigenvalues(big).cwiseAbs().maxCoeff();
}

void check_options(const GeneratorOptions& o) {
  auto bad = [](const std::string& field, double value, const std::string& rule) {
    std::ostringstream s;
    s << "sysid generate: " << field << " = " << value << " " << rule;
    throw ConfigError(s.str());
  };
  if (o.records < 1 || o.records > 20) bad("records", o.records, "must be in 1..20");
  if (!(o.duration >= 10.0 && o.duration <= 3600.0))
    bad("duration", o.duration, "must be in [10, 3600] s");
  if (!(o.rate >= 10.0 && o.rate <= 1000.0)) bad("rate", o.rate, "must be in [10, 1000] Hz");
  if (!(o.noise >= 0.0 && o.noise <= 100.0)) bad("noise", o.noise, "must be in [0, 100]");
  if (!(o.vibration_hz > 0.0 && o.vibration_hz <= 1000.0))
    bad("vibration_hz", o.vibration_hz, "must be in (0, 1000] Hz");
  if (!(o.pilot_delay >= 0.0 && o.pilot_delay <= 1.0))
    bad("pilot_delay", o.pilot_delay, "must be in [0, 1] s");
  if (!(o.excitation >= 0.0 && o.excitation <= 10.0))
    bad("excitation", o.excitation, "must be in [0, 10]");
}

// Per-channel excitation amplitudes in stick units at excitation = 1, order
// col lat lon ped: sized so that, on the R-50, attitudes swing a few degrees
// and rates a few tens of deg/s — a hover identification flight, not
// aerobatics (Mettler et al. 2002 report similar sweep excursions).
constexpr double excitation_amplitude[4] = {0.2, 0.15, 0.15, 0.1};
constexpr double remnant_fraction = 0.15;         // remnant sigma / excitation amplitude
constexpr double remnant_time_constant = 0.5;     // s
constexpr double sweep_f0 = 0.2, sweep_f1 = 3.0;  // Hz

}  // namespace

const std::array<double, 9>& sensor_noise_sigma() {
  // u v w (m/s): GPS/INS velocity class; phi theta psi (rad): 0.2 deg;
  // p q r (rad/s): 0.5 deg/s — orders of a small AHRS like the paper's
  // AEROcontrol unit (its Table 2 is not in our copy of the text).
  static const std::array<double, 9> sigma = {0.02,   0.02,   0.02,   0.0035, 0.0035,
                                              0.0035, 0.0087, 0.0087, 0.0087};
  return sigma;
}
const std::array<double, 9>& vibration_amplitude() {
  // Vibration shows mostly in the rate gyros (1 deg/s), less in the
  // estimated angles (0.05 deg) and velocities (0.01 m/s).
  static const std::array<double, 9> amplitude = {0.01,    0.01,   0.01,   0.00087, 0.00087,
                                                  0.00087, 0.0175, 0.0175, 0.0175};
  return amplitude;
}

std::vector<FlightRecord> generate_flight_records(const heli::Model& model,
                                                  const GeneratorOptions& options) {
  check_options(options);
  const double h = 1.0 / options.rate;
  const Eigen::MatrixXd a = model.a_matrix();
  const Eigen::MatrixXd b = model.b_matrix();
  const DiscreteSystem d = discretise(a, b, h, std::vector<bool>(input_count, false));

  // Pilot: LQR on the full state, then blind to flapping (a pilot sees the
  // attitude and its rates, not the rotor's tilt).
  Eigen::VectorXd q_weights(state_count);
  //           u    v    w    theta phi  q    p    a_s  b_s  r    psi
  q_weights << 0.5, 0.5, 0.5, 5.0, 5.0, 1.0, 1.0, 0.0, 0.0, 1.0, 5.0;
  const Eigen::MatrixXd q = q_weights.asDiagonal();
  const Eigen::MatrixXd r = Eigen::VectorXd::Constant(input_count, 200.0).asDiagonal();
  const Eigen::MatrixXd k_full = discrete_lqr(d.phi, d.gamma0, q, r);
  Eigen::MatrixXd k_meas(input_count, 9);
  for (int i = 0; i < 9; ++i) k_meas.col(i) = k_full.col(state_of_measured[i]);
  const int delay = static_cast<int>(std::lround(options.pilot_delay / h));
  const double radius = closed_loop_radius(d.phi, d.gamma0, k_meas, delay);
  if (!(radius < 0.9999)) {
    std::ostringstream s;
    s << "sysid generate: the simulated pilot cannot hold this model in hover (closed-loop "
         "spectral radius "
      << radius << " with a " << delay << "-sample delay)";
    throw NumericalError(s.str());
  }

  const auto samples = static_cast<Eigen::Index>(std::floor(options.duration * options.rate)) + 1;
  std::vector<FlightRecord> out;
  for (int rec = 0; rec < options.records; ++rec) {
    std::uint64_t derive = options.seed ^ (0xA5A5A5A5ULL * static_cast<std::uint64_t>(rec + 1));
    Rng rng(splitmix64(derive));
    FlightRecord record;
    record.origin = "generated record " + std::to_string(rec + 1);
    record.time.resize(samples);
    record.inputs.resize(samples, input_count);
    record.outputs.resize(samples, 9);

    // Excitation schedule: 2 s of plain hover, then one slot per channel.
    int order[4] = {0, 1, 2, 3};
    for (int i = 3; i > 0; --i) std::swap(order[i], order[rng.index(i + 1)]);
    const double quiet = 2.0;
    const double slot = (options.duration - quiet) / 4.0;
    double amplitude[4], doublet_width[4], sign[4];
    for (int c = 0; c < 4; ++c) {
      amplitude[c] = excitation_amplitude[c] * options.excitation * rng.uniform(0.8, 1.2);
      doublet_width[c] = rng.uniform(0.3, 0.8);
      sign[c] = rng.uniform() < 0.5 ? -1.0 : 1.0;
    }
    double vib_phase[9];
    for (double& ph : vib_phase) ph = rng.uniform(0.0, 2.0 * std::numbers::pi);

    Eigen::VectorXd x = Eigen::VectorXd::Zero(state_count);
    Eigen::VectorXd remnant = Eigen::VectorXd::Zero(input_count);
    const double remnant_decay = std::exp(-h / remnant_time_constant);
    std::deque<Eigen::VectorXd> seen;  // measurements the pilot has yet to react to
    const auto& sigma = sensor_noise_sigma();
    const auto& vib = vibration_amplitude();
    for (Eigen::Index k = 0; k < samples; ++k) {
      const double t = static_cast<double>(k) * h;
      Eigen::VectorXd measured(9);
      for (int i = 0; i < 9; ++i)
        measured(i) =
            x(state_of_measured[i]) +
            options.noise *
                (sigma[static_cast<std::size_t>(i)] * rng.normal() +
                 vib[static_cast<std::size_t>(i)] *
                     std::sin(2.0 * std::numbers::pi * options.vibration_hz * t + vib_phase[i]));
      seen.push_back(measured);
      Eigen::VectorXd acted_on = Eigen::VectorXd::Zero(9);
      if (static_cast<int>(seen.size()) > delay) {
        acted_on = seen.front();
        seen.pop_front();
      }
      Eigen::VectorXd command = -k_meas * acted_on;
      for (int c = 0; c < 4; ++c) {
        remnant(c) = remnant_decay * remnant(c) + std::sqrt(1.0 - remnant_decay * remnant_decay) *
                                                      remnant_fraction * amplitude[c] *
                                                      rng.normal();
        command(c) += remnant(c);
      }
      const double since = t - quiet;
      if (since >= 0.0) {
        const int position = std::min(3, static_cast<int>(since / slot));
        const int channel = order[position];
        const double local = since - position * slot;
        const double sweep_length = 0.7 * slot;
        if (local < sweep_length) {
          // Linear chirp: phase = 2 pi (f0 t + (f1 - f0) t^2 / (2 T)).
          const double phase =
              2.0 * std::numbers::pi *
              (sweep_f0 * local + (sweep_f1 - sweep_f0) * local * local / (2.0 * sweep_length));
          command(channel) += amplitude[channel] * std::sin(phase);
        } else {
          const double into = local - sweep_length - 1.0;
          const double w = doublet_width[channel];
          if (into >= 0.0 && into < w)
            command(channel) += sign[channel] * amplitude[channel];
          else if (into >= w && into < 2.0 * w)
            command(channel) -= sign[channel] * amplitude[channel];
        }
      }
      record.time(k) = t;
      record.inputs.row(k) = command.transpose();
      record.outputs.row(k) = measured.transpose();
      x = d.phi * x + d.gamma0 * command;
      if (!x.allFinite())
        throw NumericalError("sysid generate: simulation diverged in " + record.origin);
    }
    std::ostringstream note;
    note << "generated by optbench sysid generate: model '" << model.name << "', record " << rec + 1
         << " of " << options.records << ", seed " << options.seed << ", noise " << options.noise
         << ", vibration " << options.vibration_hz << " Hz, pilot delay " << options.pilot_delay
         << " s, excitation " << options.excitation;
    record.comments.push_back(note.str());
    std::ostringstream order_note;
    order_note << "excitation order (sweep 0.2-3 Hz then doublet per channel):";
    for (int c : order) order_note << ' ' << input_columns[static_cast<std::size_t>(c)];
    record.comments.push_back(order_note.str());
    out.push_back(std::move(record));
  }
  return out;
}

}  // namespace optbench::sysid
