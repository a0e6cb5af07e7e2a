// qsddre._qsddre.plant: both plants' right-hand sides and one zero-order-hold
// step, the Section 6 SDC factorisations, the quaternion helpers of Section 2
// and the state layouts by name. Plant states and inputs are checked finite
// here (the plant functions compute whatever they are given).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <memory>

#include "models/quadrotor/euler_plant.hpp"
#include "models/quadrotor/plant_input.hpp"
#include "models/quadrotor/quaternion.hpp"
#include "models/quadrotor/quaternion_plant.hpp"
#include "models/quadrotor/sdc_factorisation.hpp"
#include "models/quadrotor/state_layout.hpp"
#include "python/src/bindings.hpp"
#include "python/src/numpy_arrays.hpp"

namespace py = pybind11;
namespace qq = qsddre::quadrotor;

namespace qsddre::python {
namespace {

Eigen::VectorXd finite_vector(const py::handle& object, std::string_view argument, std::int64_t size,
                              std::string_view what) {
  Eigen::VectorXd v = vector_argument(object, argument, size, what);
  require_finite(v, argument);
  return v;
}

qq::QuadrotorParameters parameters_from(const py::handle& object) {
  qq::QuadrotorParameters p;
  if (object.is_none()) return p;
  for (const auto& [key_object, value] : py::cast<py::dict>(object)) {
    const std::string key = py::str(key_object).cast<std::string>();
    if (key == "mass_kg")
      p.mass_kg = value.cast<double>();
    else if (key == "gravity_m_per_s2")
      p.gravity_m_per_s2 = value.cast<double>();
    else if (key == "drag_kg_per_s")
      p.drag_kg_per_s = finite_vector(value, "parameters['drag_kg_per_s']", 3, "");
    else if (key == "inertia_kg_m2")
      p.inertia_kg_m2 = finite_vector(value, "parameters['inertia_kg_m2']", 3, "");
    else
      throw std::invalid_argument("parameters: unknown key '" + key +
                                  "'; valid keys: drag_kg_per_s, gravity_m_per_s2, inertia_kg_m2, mass_kg");
  }
  if (const std::string problem = qq::validation_error(p); !problem.empty())
    throw std::invalid_argument("parameters: " + problem);
  return p;
}

quadrotor::ControlCommand command_from(double thrust_n, const py::handle& torque_nm) {
  quadrotor::ControlCommand c;
  c.thrust_n = thrust_n;
  c.torque_nm = finite_vector(torque_nm, "torque_nm", 3, "tau_x, tau_y, tau_z");
  Eigen::Matrix<double, 1, 1> thrust{thrust_n};
  require_finite(thrust, "thrust_n");
  return c;
}

constexpr const char* kQuaternionLayout = "13 = the quaternion plant's state";
constexpr const char* kEulerLayout = "12 = the Euler plant's state";

qq::QuaternionState quaternion_state(const py::handle& x) {
  return finite_vector(x, "x", qq::quaternion_state::kSize, kQuaternionLayout);
}

std::unique_ptr<qq::QuadrotorPlant> make_plant(const std::string& plant, const qq::QuadrotorParameters& p) {
  if (plant == "quaternion") return std::make_unique<qq::QuaternionPlant>(p);
  if (plant == "euler") return std::make_unique<qq::EulerPlant>(p);
  throw std::invalid_argument("plant: unknown plant '" + plant + "'; valid choices: euler, quaternion");
}

Eigen::VectorXd plant_state(const qq::QuadrotorPlant& plant, const py::handle& x) {
  const bool quaternion = plant.kind() == quadrotor::PlantKind::Quaternion;
  Eigen::VectorXd state = finite_vector(x, "x", plant.dimension(), quaternion ? kQuaternionLayout : kEulerLayout);
  if (const auto problem = plant.representation_error(state)) throw std::invalid_argument("x: " + *problem);
  return state;
}

Eigen::VectorXd rhs(const std::string& plant_name, const py::handle& x, double thrust_n, const py::handle& torque_nm,
                    const py::handle& parameters) {
  const auto plant = make_plant(plant_name, parameters_from(parameters));
  const Eigen::VectorXd state = plant_state(*plant, x);
  plant->hold_input(command_from(thrust_n, torque_nm));
  Eigen::VectorXd derivative(plant->dimension());
  plant->rhs(0.0, state, derivative);
  return derivative;
}

Eigen::VectorXd zoh_step(const std::string& plant_name, const py::handle& x, double thrust_n,
                         const py::handle& torque_nm, double dt_s, const std::string& integrator_name,
                         double max_step_s, const py::handle& parameters) {
  const auto plant = make_plant(plant_name, parameters_from(parameters));
  Eigen::VectorXd state = plant_state(*plant, x);
  plant->hold_input(command_from(thrust_n, torque_nm));
  ode::IntegratorOptions options;
  options.max_step_s = max_step_s;
  const auto integrator = ode::integrator_registry().create(integrator_name, options);
  ode::IntegrationResult result;
  {
    py::gil_scoped_release release;
    result = integrator->integrate(*plant, 0.0, dt_s, state);
  }
  if (!result.ok())
    throw std::runtime_error("integrator " + integrator_name + ": " + std::string(ode::to_string(result.status)) +
                             (result.message.empty() ? "" : ": " + result.message));
  return state;
}

py::tuple sdc(const qq::SubsystemSdc& s) {
  return py::make_tuple(Eigen::MatrixXd(s.state_matrix), Eigen::MatrixXd(s.input_matrix));
}

py::dict layout(int position, int attitude, const char* attitude_name, int attitude_size, int velocity, int body_rate,
                int size) {
  py::dict d;
  d["position_m"] = py::slice(position, position + 3, 1);
  d[attitude_name] = py::slice(attitude, attitude + attitude_size, 1);
  d["velocity_m_per_s"] = py::slice(velocity, velocity + 3, 1);
  d["body_rate_rad_per_s"] = py::slice(body_rate, body_rate + 3, 1);
  d["size"] = size;
  return d;
}

Eigen::Vector4d quaternion_argument(const py::handle& q, std::string_view argument) {
  return finite_vector(q, argument, 4, "q0 q1 q2 q3, scalar first");
}

}  // namespace

void bind_plant(py::module_& m) {
  m.def("rhs", &rhs, py::arg("plant"), py::arg("x"), py::arg("thrust_n"), py::arg("torque_nm"), py::arg("parameters"));
  m.def("zoh_step", &zoh_step, py::arg("plant"), py::arg("x"), py::arg("thrust_n"), py::arg("torque_nm"),
        py::arg("dt_s"), py::arg("integrator"), py::arg("max_step_s"), py::arg("parameters"));
  m.def("state_names", [](const std::string& plant) { return make_plant(plant, {})->state_names(); });
  namespace qs = qq::quaternion_state;
  namespace es = qq::euler_state;
  m.attr("QUATERNION_STATE") =
      layout(qs::kPosition, qs::kQuaternion, "quaternion", 4, qs::kVelocity, qs::kBodyRate, qs::kSize);
  m.attr("EULER_STATE") =
      layout(es::kPosition, es::kEuler, "roll_pitch_yaw_rad", 3, es::kVelocity, es::kBodyRate, es::kSize);
  m.def(
      "translation_sdc",
      [](const py::handle& x, const py::handle& parameters) {
        return sdc(qq::translation_sdc(parameters_from(parameters), quaternion_state(x)));
      },
      py::arg("x"), py::arg("parameters"));
  m.def(
      "orientation_sdc",
      [](const py::handle& x, const py::handle& parameters) {
        return sdc(qq::orientation_sdc(parameters_from(parameters), quaternion_state(x)));
      },
      py::arg("x"), py::arg("parameters"));
  m.def(
      "translation_subsystem_state",
      [](const py::handle& x) { return Eigen::VectorXd(qq::translation_subsystem_state(quaternion_state(x))); },
      py::arg("x"));
  m.def(
      "orientation_subsystem_state",
      [](const py::handle& x) { return Eigen::VectorXd(qq::orientation_subsystem_state(quaternion_state(x))); },
      py::arg("x"));
  // Quaternion helpers (Section 2, scalar first, Hamilton product).
  m.def(
      "quaternion_product",
      [](const py::handle& q, const py::handle& p) {
        return Eigen::VectorXd(qq::quaternion_product(quaternion_argument(q, "q"), quaternion_argument(p, "p")));
      },
      py::arg("q"), py::arg("p"));
  m.def(
      "quaternion_product_matrix",
      [](const py::handle& q) { return Eigen::MatrixXd(qq::quaternion_product_matrix(quaternion_argument(q, "q"))); },
      py::arg("q"));
  m.def(
      "quaternion_conjugate",
      [](const py::handle& q) { return Eigen::VectorXd(qq::quaternion_conjugate(quaternion_argument(q, "q"))); },
      py::arg("q"));
  m.def(
      "rotation_matrix",
      [](const py::handle& q) { return Eigen::MatrixXd(qq::rotation_matrix(quaternion_argument(q, "q"))); },
      py::arg("q"));
  m.def(
      "quaternion_from_euler",
      [](const py::handle& rpy) {
        return Eigen::VectorXd(
            qq::quaternion_from_euler(finite_vector(rpy, "roll_pitch_yaw_rad", 3, "roll, pitch, yaw")));
      },
      py::arg("roll_pitch_yaw_rad"));
  m.def(
      "euler_from_quaternion",
      [](const py::handle& q) { return Eigen::VectorXd(qq::euler_from_quaternion(quaternion_argument(q, "q"))); },
      py::arg("q"));
  m.def(
      "quaternion_from_axis_angle",
      [](const py::handle& axis, double angle_rad) {
        return Eigen::VectorXd(qq::quaternion_from_axis_angle(finite_vector(axis, "axis", 3, "x, y, z"), angle_rad));
      },
      py::arg("axis"), py::arg("angle_rad"));
  m.def(
      "normalized_quaternion",
      [](const py::handle& q) { return Eigen::VectorXd(qq::normalized_quaternion(quaternion_argument(q, "q"))); },
      py::arg("q"));
}

}  // namespace qsddre::python
