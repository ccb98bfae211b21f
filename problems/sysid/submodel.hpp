#pragma once
// The three sub-models into which the identification is split, following
// Kim, Dharmayanda, Kang, Budiyono, Lee & Adiprawita (ref. 24 of Ma, Wu &
// Ding 2017): attitude dynamics; longitudinal & lateral velocity; heave
// velocity & yaw rate. Each is a linear continuous-time system cut out of
// eq. (1); signals from outside the sub-model enter as measured inputs.
//
//  attitude   states [theta phi q p a_s b_s]; inputs lat, lon (ZOH) and the
//             measured u, v (FOH). 13 parameters: M_u M_v M_a L_u L_v L_b tau
//             A_b B_a A_lat A_lon B_lat B_lon. Fitted outputs theta phi q p.
//  velocity   states [u v] plus the attitude helper [q p a_s b_s] (parameters
//             fixed, driven by lat, lon and measured u, v) that supplies the
//             unmeasured flapping; measured theta, phi enter as FOH inputs.
//             2 parameters: X_u Y_v. Fitted outputs u v.
//  heave_yaw  states [w r] plus the same attitude helper; measured v (FOH)
//             and col, ped (ZOH). 10 parameters: Z_w Z_a Z_b Z_r Z_col N_v N_p
//             N_r N_col N_ped. Fitted outputs w r.
// Together the three cover all 25 parameters of eq. (1).
//
// Costs, on residuals weighted by 1/||y_c - mean(y_c)|| per fitted channel c
// (so each channel contributes its normalised squared error):
//  output error (OE): the sub-model is simulated over the whole record,
//    inputs as recorded, flapping starting at 0. The initial values of the
//    fitted states are nuisance parameters, one set per record, eliminated
//    in closed form by variable projection (Golub & Pereyra, SIAM J. Numer.
//    Anal. 10(2), 1973): the output is linear in them, so for given model
//    parameters their least-squares values are solved for exactly. Starting
//    from the noisy measured sample instead leaves a persistent offset in
//    the integrated attitudes that biases the fit.
//  prediction error (PEM): one-step-ahead prediction; before each step every
//    state with a measured channel is reset to the measurement, the hidden
//    flapping states keep the predictor's own values.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "../../core/types.hpp"
#include "../helicopter/model.hpp"
#include "flight_record.hpp"

namespace optbench::sysid {

enum class SubModel { attitude, velocity, heave_yaw };
enum class Cost { output_error, prediction_error };

std::string_view to_string(SubModel s);
std::string_view to_string(Cost c);                // "oe" / "pem"
SubModel parse_submodel(const std::string& text);  // ConfigError naming the value
Cost parse_cost(const std::string& text);

// Names of the heli::Model parameters the sub-model identifies, and their
// search bounds (wide, physically signed ranges for a small helicopter in
// hover; see README.md for the reasoning per parameter).
const std::vector<std::string_view>& submodel_parameters(SubModel s);
Bounds submodel_bounds(SubModel s);
// Names of the fitted output channels (measured_columns names).
std::vector<std::string_view> submodel_outputs(SubModel s);

// One sub-model's cost on a set of records. Immutable after construction, so
// residuals() is safe to call from several threads at once.
class SubModelCost {
 public:
  // `fixed` supplies every parameter outside the sub-model (for velocity and
  // heave_yaw: the attitude helper's). `passes` of eq. (2) smoothing are
  // applied to the measured outputs (not to the recorded commands).
  // The records are read, not kept: only their smoothed outputs and the
  // sub-model's inputs are (9 + inputs doubles per sample).
  SubModelCost(SubModel sub_model, Cost cost, const std::vector<FlightRecord>& records, int passes,
               const heli::Model& fixed);

  [[nodiscard]] SubModel sub_model() const { return sub_model_; }
  [[nodiscard]] Cost cost_kind() const { return cost_; }
  [[nodiscard]] Eigen::Index parameter_count() const;
  [[nodiscard]] Eigen::Index residual_count() const { return residual_count_; }

  // Weighted residuals at parameters x (out has residual_count() entries).
  // Diverging simulations give large but finite residuals, never NaN.
  void residuals(const VectorRef& x, Eigen::Ref<Eigen::VectorXd> out) const;
  [[nodiscard]] double cost(const VectorRef& x) const;  // sum of squared residuals

  // The model `fixed` with the sub-model's parameters replaced by x, and back.
  [[nodiscard]] heli::Model model_with(const VectorRef& x) const;
  [[nodiscard]] Vector parameters_of(const heli::Model& m) const;

  // Predicted fitted outputs (N x outputs) for record i under this cost's
  // mode, row 0 being the initial condition.
  [[nodiscard]] Eigen::MatrixXd predict(const VectorRef& x, std::size_t record) const;
  // The record's measured outputs after smoothing (N x 9).
  [[nodiscard]] const Eigen::MatrixXd& smoothed_outputs(std::size_t record) const;
  [[nodiscard]] std::size_t record_count() const { return prepared_.size(); }

 private:
  struct Prepared {
    double step = 0.0;
    Eigen::MatrixXd smoothed;  // N x 9 measured outputs after smoothing
    Eigen::MatrixXd drive;     // N x inputs of the sub-model
  };
  template <class Sink>
  void run(const VectorRef& x, std::size_t record, Sink&& sink) const;
  // OE prediction with the initial fitted states projected out; returns the
  // first diverged sample, or 0 if none (rows from there on are undefined).
  // keep_sensitivity: store the initial-state sensitivities (faster) or
  // simulate twice (n fitted^2 doubles less memory); the same result.
  Eigen::Index simulate_output_error(const VectorRef& x, std::size_t record,
                                     Eigen::MatrixXd& predicted, bool keep_sensitivity) const;

  SubModel sub_model_;
  Cost cost_;
  heli::Model fixed_;
  std::vector<Prepared> prepared_;
  Eigen::VectorXd output_weight_;  // per fitted output
  Eigen::Index residual_count_ = 0;
};

}  // namespace optbench::sysid
