// `optbench.control` (the control toolkit, control/control.hpp) and
// `optbench.helicopter` (the hover controller of Ma, Wu & Ding 2017,
// problems/helicopter/design.hpp): matrices in and out as numpy arrays, so a
// design can be inspected and its step responses plotted in a notebook.
#include <cmath>

#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "../control/control.hpp"
#include "../problems/helicopter/design.hpp"
#include "../problems/helicopter/model.hpp"
#include "bindings.hpp"

namespace optbench::python {

namespace {

using control::Matrix;

using control::CareSolution;
using control::StateSpace;

constexpr auto care_fields =
    dict_fields(DictField{"P", &CareSolution::P},
                DictField{"relative_residual", &CareSolution::relative_residual},
                DictField{"closed_loop_max_real", &CareSolution::closed_loop_max_real},
                DictField{"sign_iterations", &CareSolution::sign_iterations},
                DictField{"refinement_steps", &CareSolution::refinement_steps});
constexpr auto state_space_fields =
    dict_fields(DictField{"A", &StateSpace::A}, DictField{"B", &StateSpace::B},
                DictField{"C", &StateSpace::C}, DictField{"D", &StateSpace::D});

py::dict care_dict(const CareSolution& s) { return to_dict(s, care_fields); }

// A gain (LQR's K, Kalman's L) with the Riccati solution it came from.
py::dict gain_dict(const control::CareSolution& riccati, const char* name, const Matrix& gain) {
  py::dict d = care_dict(riccati);
  d[name] = gain;
  return d;
}

py::dict state_space_dict(const StateSpace& s) { return to_dict(s, state_space_fields); }

// A design with the model it was made for (the LQG/LTR functions need both).
struct PyDesign {
  heli::Model model;
  heli::Weights weights;
  heli::Design design;
};

heli::Model model_from(const py::object& model) {
  if (model.is_none()) return heli::load_model_or_default("");
  if (py::isinstance<py::str>(model) || py::hasattr(model, "__fspath__"))
    return heli::load_model_or_default(py::str(py::module_::import("os").attr("fspath")(model)));
  if (py::isinstance<py::dict>(model)) {
    nlohmann::json document = to_json(model, "model");
    if (!document.contains("format")) document["format"] = "optbench-helicopter-model/1";
    return heli::model_from_json(document, "model (Python dict)");
  }
  throw ConfigError(
      "model: expected None (the built-in Mettler R-50), a model file path or a "
      "model dict (as helicopter.default_model() returns), got " +
      py::repr(model).cast<std::string>());
}

heli::Weights weights_from(const py::object& z, const py::object& weights) {
  if (z.is_none() == weights.is_none())
    throw ConfigError("give exactly one of z (exponents, n = 10^z) and weights (n1..n8)");
  if (!z.is_none()) {
    const Vector v = vector_from(z, "z", 8);
    for (Eigen::Index i = 0; i < 8; ++i)
      if (!std::isfinite(v(i)))
        throw ConfigError("z[" + std::to_string(i) + "] = " + std::to_string(v(i)) +
                          " must be finite");
    return heli::Weights::from_exponents(v);
  }
  return heli::Weights::from_values(vector_from(weights, "weights", 8));
}

const char* outcome_name(heli::Fitness::Outcome o) {
  switch (o) {
    case heli::Fitness::Outcome::ok: return "ok";
    case heli::Fitness::Outcome::design_failed: return "design_failed";
    case heli::Fitness::Outcome::unstable: return "unstable";
  }
  return "unknown";
}

const auto fitness_fields = dict_fields(
    DictField{"f", &heli::Fitness::f}, DictField{"itae", &heli::Fitness::itae},
    DictField{"effort", &heli::Fitness::effort}, DictField{"stable", &heli::Fitness::stable},
    DictField{"outcome", [](const heli::Fitness& f) { return outcome_name(f.outcome); }},
    DictField{"max_real_eig", &heli::Fitness::max_real_eig});
const auto step_response_fields = dict_fields(
    DictField{"time", &heli::StepResponse::time}, DictField{"states", &heli::StepResponse::states},
    DictField{"position",
              [](const heli::StepResponse& s) {
                return Matrix(s.states.middleRows(heli::position_offset, 3));
              }},
    DictField{"inputs", &heli::StepResponse::inputs});
constexpr auto loop_recovery_fields = dict_fields(
    DictField{"omega", &heli::LoopRecovery::omega}, DictField{"loop", &heli::LoopRecovery::loop},
    DictField{"target", &heli::LoopRecovery::target}, DictField{"gap", &heli::LoopRecovery::gap});

py::dict fitness_dict(const heli::Fitness& f) { return to_dict(f, fitness_fields); }

// After the filter's Riccati solution (care_fields).
const auto lqg_fields = dict_fields(
    DictField{"L", &heli::LqgController::L},
    DictField{"controller",
              [](const heli::LqgController& c) { return state_space_dict(c.controller); }},
    DictField{"k_lqg", [](const heli::LqgController& c) { return state_space_dict(c.k_lqg); }});

}  // namespace

void bind_control(py::module_& parent) {
  auto m = parent.def_submodule(
      "control",
      "Control toolkit for small dense systems (control/control.hpp): Riccati, LQR/LQI, Kalman, "
      "ZOH, eigenvalues, singular values. Failures raise optbench.NumericalError.");
  m.def(
      "solve_care",
      [](const Matrix& a, const Matrix& b, const Matrix& q, const Matrix& r) {
        return care_dict(control::solve_care(a, b, q, r));
      },
      py::arg("A"), py::arg("B"), py::arg("Q"), py::arg("R"),
      "Stabilising solution of A'P + PA - P B R^-1 B' P + Q = 0.");
  m.def(
      "lqr",
      [](const Matrix& a, const Matrix& b, const Matrix& q, const Matrix& r) {
        const auto reg = control::lqr(a, b, q, r);
        return gain_dict(reg.riccati, "K", reg.K);
      },
      py::arg("A"), py::arg("B"), py::arg("Q"), py::arg("R"), "u = -K x minimising x'Qx + u'Ru.");
  m.def(
      "lqi_augment",
      [](const Matrix& a, const Matrix& b, const Matrix& c) {
        const auto aug = control::lqi_augment(a, b, c);
        return py::make_tuple(aug.A, aug.B);
      },
      py::arg("A"), py::arg("B"), py::arg("C"), "(A_aug, B_aug) = ([A 0; C 0], [B; 0]).");
  m.def(
      "lqi",
      [](const Matrix& a, const Matrix& b, const Matrix& c, const Matrix& q, const Matrix& r) {
        const auto reg = control::lqi(a, b, c, q, r);
        return gain_dict(reg.riccati, "K", reg.K);
      },
      py::arg("A"), py::arg("B"), py::arg("C"), py::arg("Q"), py::arg("R"),
      "LQR on the LQI-augmented system; K = [K_x K_i].");
  m.def(
      "kalman_gain",
      [](const Matrix& a, const Matrix& c, const Matrix& g, const Matrix& qn, const Matrix& rn) {
        const auto est = control::kalman_gain(a, c, g, qn, rn);
        return gain_dict(est.riccati, "L", est.L);
      },
      py::arg("A"), py::arg("C"), py::arg("G"), py::arg("Qn"), py::arg("Rn"),
      "Steady-state Kalman gain L = P C' Rn^-1.");
  m.def("solve_lyapunov", &control::solve_lyapunov, py::arg("A"), py::arg("W"),
        "X with A'X + XA + W = 0.");
  m.def("expm", &control::expm, py::arg("A"), "Matrix exponential.");
  m.def(
      "c2d_zoh",
      [](const Matrix& a, const Matrix& b, double dt) {
        const auto d = control::c2d_zoh(a, b, dt);
        return py::make_tuple(d.Phi, d.Gamma);
      },
      py::arg("A"), py::arg("B"), py::arg("dt"), "(Phi, Gamma) of the exact zero-order hold.");
  m.def("eigenvalues", &control::eigenvalues, py::arg("A"));
  m.def("max_real_eigenvalue", &control::max_real_eigenvalue, py::arg("A"));
  m.def("is_hurwitz", &control::is_hurwitz, py::arg("A"), py::arg("margin") = 0.0);
  m.def(
      "singular_values",
      [](const Matrix& a, const Matrix& b, const Matrix& c, const Matrix& d,
         const control::Vector& omega) {
        return control::singular_values(control::StateSpace{a, b, c, d}, omega);
      },
      py::arg("A"), py::arg("B"), py::arg("C"), py::arg("D"), py::arg("omega"),
      "Singular values of C (jwI - A)^-1 B + D, descending, one column per omega.");
  m.def("logspace", &control::logspace, py::arg("lo"), py::arg("hi"), py::arg("n"));
}

void bind_helicopter(py::module_& parent) {
  auto m = parent.def_submodule(
      "helicopter",
      "The helicopter hover controller of Ma, Wu & Ding 2017 (problems/helicopter/design.hpp): "
      "inner attitude LQI, outer position LQI, conversion unit G_a, 20-state closed loop, step "
      "responses, fitness F, LQG/LTR.");
  m.attr("closed_loop_states") = heli::closed_loop_states;
  m.attr("position_offset") = heli::position_offset;

  m.def(
      "default_model", [] { return from_json(heli::model_to_json(heli::mettler_r50())); },
      "The built-in Mettler R-50 hover model as a model dict.");
  m.def(
      "load_model",
      [](const py::object& path) { return from_json(heli::model_to_json(model_from(path))); },
      py::arg("path"), "A model file (optbench-helicopter-model/1) as a model dict.");

  py::class_<PyDesign, std::shared_ptr<PyDesign>>(
      m, "Design",
      "One controller design. Matrices are numpy arrays; status is 'ok' or why a step failed "
      "(the matrices of the steps before it are filled in).")
      .def_property_readonly("status",
                             [](const PyDesign& d) { return heli::to_string(d.design.status); })
      .def_property_readonly("failure", [](const PyDesign& d) { return d.design.failure; })
      .def_property_readonly("weights",
                             [](const PyDesign& d) {
                               return std::vector<double>(d.weights.n.begin(), d.weights.n.end());
                             })
      .def_property_readonly(
          "model", [](const PyDesign& d) { return from_json(heli::model_to_json(d.model)); })
      .def_property_readonly("A_bar", [](const PyDesign& d) { return d.design.A_bar; })
      .def_property_readonly("B_bar", [](const PyDesign& d) { return d.design.B_bar; })
      .def_property_readonly("K", [](const PyDesign& d) { return d.design.K; })
      .def_property_readonly("K_x", [](const PyDesign& d) { return d.design.K_x; })
      .def_property_readonly("K_i", [](const PyDesign& d) { return d.design.K_i; })
      .def_property_readonly("P_inner", [](const PyDesign& d) { return d.design.P_inner; })
      .def_property_readonly("inner_residual",
                             [](const PyDesign& d) { return d.design.inner_residual; })
      .def_property_readonly("inner_max_real",
                             [](const PyDesign& d) { return d.design.inner_max_real; })
      .def_property_readonly("F", [](const PyDesign& d) { return d.design.F_gain; })
      .def_property_readonly("P_outer", [](const PyDesign& d) { return d.design.P_outer; })
      .def_property_readonly("outer_residual",
                             [](const PyDesign& d) { return d.design.outer_residual; })
      .def_property_readonly("outer_max_real",
                             [](const PyDesign& d) { return d.design.outer_max_real; })
      .def_property_readonly("G_a", [](const PyDesign& d) { return d.design.G_a; })
      .def_property_readonly("G_a_condition",
                             [](const PyDesign& d) { return d.design.G_a_condition; })
      .def_property_readonly("A_closed", [](const PyDesign& d) { return d.design.A_closed; })
      .def_property_readonly("B_closed", [](const PyDesign& d) { return d.design.B_closed; })
      .def_property_readonly("C_input", [](const PyDesign& d) { return d.design.C_input; })
      .def_property_readonly(
          "eigenvalues",
          [](const PyDesign& d) { return Eigen::VectorXcd(d.design.closed_loop_eigenvalues); })
      .def_property_readonly("max_real_eig",
                             [](const PyDesign& d) { return d.design.max_real_eig; })
      .def_property_readonly("stable", [](const PyDesign& d) { return d.design.stable; })
      .def("__repr__", [](const PyDesign& d) {
        return "<optbench.helicopter.Design status=" + heli::to_string(d.design.status) +
               " stable=" + (d.design.stable ? "True" : "False") +
               " max_real_eig=" + std::to_string(d.design.max_real_eig) + ">";
      });

  m.def(
      "design",
      [](const py::object& z, const py::object& weights, const py::object& model) {
        auto d = std::make_shared<PyDesign>();
        d->model = model_from(model);
        d->weights = weights_from(z, weights);
        py::gil_scoped_release release;
        d->design = heli::design_controller(d->model, d->weights);
        return d;
      },
      py::arg("z") = py::none(), py::arg("weights") = py::none(), py::arg("model") = py::none(),
      "The whole design chain for weights n = 10^z (or raw weights).");
  m.def(
      "evaluate",
      [](const py::object& z, const py::object& weights, const py::object& model, double l1,
         double l2) {
        const heli::Model mdl = model_from(model);
        const heli::Weights w = weights_from(z, weights);
        if (!(l1 >= 0.0) || !(l2 >= 0.0) || !std::isfinite(l1) || !std::isfinite(l2))
          throw ConfigError("l1, l2: must be finite and >= 0");
        heli::Fitness f;
        {
          py::gil_scoped_release release;
          f = heli::FitnessEvaluator(mdl, heli::FitnessOptions{l1, l2})
                  .evaluate(w, heli::FitnessDetail::with_eigenvalues);
        }
        return fitness_dict(f);
      },
      py::arg("z") = py::none(), py::arg("weights") = py::none(), py::arg("model") = py::none(),
      py::arg("l1") = 1.0, py::arg("l2") = 1.0,
      "The fitness F = l1 ITAE + l2 effort (penalties for failed or unstable designs), as the "
      "'helicopter' problem computes it.");
  m.def(
      "step_response",
      [](const PyDesign& d, int axis, double duration, double dt) {
        if (axis < 0 || axis > 2)
          throw ConfigError("axis = " + std::to_string(axis) + " must be 0 (N), 1 (E) or 2 (D)");
        if (d.design.status != heli::DesignStatus::ok)
          throw ConfigError("step_response: the design failed (" + d.design.failure + ")");
        if (!(duration > 0.0) || !(dt > 0.0) || !std::isfinite(duration) || !std::isfinite(dt) ||
            dt > duration)
          throw ConfigError("duration, dt: need 0 < dt <= duration");
        heli::StepResponse s;
        {
          py::gil_scoped_release release;
          s = heli::simulate_step(d.design, axis, duration, dt);
        }
        py::dict out = to_dict(s, step_response_fields);
        out["axis"] = axis;
        return out;
      },
      py::arg("design"), py::arg("axis"), py::arg("duration") = 20.0, py::arg("dt") = 0.01,
      "Unit step of the position reference along axis 0 (N), 1 (E) or 2 (D): time (samples+1), "
      "states (20 x samples+1), position (3 x samples+1, rows N E D), inputs (4 x samples+1, "
      "col lat lon ped).");
  m.def(
      "fitness_by_simulation",
      [](const PyDesign& d, double l1, double l2) {
        if (d.design.status != heli::DesignStatus::ok || !d.design.stable)
          throw ConfigError("fitness_by_simulation: needs a stable design");
        return fitness_dict(heli::fitness_by_simulation(d.design, heli::FitnessOptions{l1, l2}));
      },
      py::arg("design"), py::arg("l1") = 1.0, py::arg("l2") = 1.0,
      "F by the sample-by-sample reference simulation (slow; checks the fast path).");
  m.def(
      "inner_plant", [](const PyDesign& d) { return state_space_dict(heli::inner_plant(d.model)); },
      py::arg("design"), "G(s): inputs [lat lon ped], outputs [phi theta psi], as A, B, C, D.");
  m.def(
      "target_loop",
      [](const PyDesign& d) { return state_space_dict(heli::target_loop(d.design)); },
      py::arg("design"), "Target loop G_g(s) = K (sI - A_bar)^-1 B_bar as A, B, C, D.");
  m.def(
      "lqg",
      [](const PyDesign& d, double rho) {
        const auto c = heli::lqg_controller(d.model, d.design, rho);
        return to_dict(c, lqg_fields, care_dict(c.filter));
      },
      py::arg("design"), py::arg("rho"),
      "Kalman filter (Q_f = rho I, R_f = I) and the LQG controller; raises "
      "optbench.NumericalError when the filter Riccati equation fails.");
  m.def(
      "loop_recovery",
      [](const PyDesign& d, double rho, const control::Vector& omega) {
        return to_dict(heli::loop_recovery(d.model, d.design, rho, omega), loop_recovery_fields);
      },
      py::arg("design"), py::arg("rho"), py::arg("omega"),
      "Singular values of K_LQG G and of the target loop over omega, and their gap.");
}

}  // namespace optbench::python
