#pragma once
// Synthetic hover flight records from a heli::Model, standing in for the
// paper's TREX-600 logs (Ma, Wu & Ding 2017, section 2.1: hover held by a
// pilot, 50 Hz, three to five flights of at least 50 s).
//
// Plant: eq. (1) with psi, discretised exactly (ZOH) at the sample rate, from
// trim (all deviations zero) at t = 0. Pilot: a stabilising discrete LQR
// state feedback (the bare hover is unstable) acting on measurements that
// are `pilot_delay` old and carry the sensor noise, with no access to the
// flapping states, plus a remnant (first-order low-passed white noise).
// Excitation on top, channel by channel in a per-record shuffled order: a
// linear frequency sweep 0.2 -> 3 Hz, then a doublet. Sensors: white noise
// and a structural vibration (sinusoid at the rotor frequency, random phase
// per channel) on every measured channel; the recorded commands are exact.
// All levels (per unit `noise`) are in README.md and in the generator.json
// written next to the records; each record names its settings in its header.
#include <cstdint>
#include <vector>

#include "../helicopter/model.hpp"
#include "flight_record.hpp"

namespace optbench::sysid {

struct GeneratorOptions {
  int records = 4;         // 1..20
  double duration = 60.0;  // s per record, >= 10
  double rate = 50.0;      // Hz (paper: 50)
  std::uint64_t seed = 1;
  double noise = 1.0;          // multiplies every sensor noise and vibration level, >= 0
  double vibration_hz = 14.2;  // Yamaha R-50 main rotor, 850 rpm (Mettler et al. 2002)
  double pilot_delay = 0.1;    // s, pilot's perception-action delay
  double excitation = 1.0;     // multiplies the sweep/doublet/remnant amplitudes
};

// Checks every option (ConfigError naming it) and the pilot's closed loop
// (NumericalError if the feedback cannot hold this model in hover).
std::vector<FlightRecord> generate_flight_records(const heli::Model& model,
                                                  const GeneratorOptions& options);

// Sensor noise standard deviation and vibration amplitude per measured
// channel at noise = 1, measured_columns order.
const std::array<double, 9>& sensor_noise_sigma();
const std::array<double, 9>& vibration_amplitude();

}  // namespace optbench::sysid
