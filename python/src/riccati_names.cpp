// Names of the library's enums and options for Python (riccati_names.hpp).
#include "python/src/riccati_names.hpp"

#include <functional>
#include <map>
#include <stdexcept>

namespace py = pybind11;

namespace qsddre::python {

riccati::RiccatiStatus riccati_status_from_name(std::string_view name, std::string_view argument) {
  std::string valid;
  // The statuses are consecutive from Success; to_string names each and
  // answers "unknown" past the last.
  for (int k = 0;; ++k) {
    const auto status = static_cast<riccati::RiccatiStatus>(k);
    const std::string_view text = riccati::to_string(status);
    if (text == "unknown") break;
    if (text == name) return status;
    valid += (valid.empty() ? "" : ", ") + std::string(text);
  }
  throw std::invalid_argument(std::string(argument) + ": unknown status '" + std::string(name) +
                              "'; valid choices: " + valid);
}

namespace {

using Setter = std::function<void(riccati::RiccatiSolverOptions&, const py::handle&, const std::string&)>;

double number(const py::handle& value, const std::string& key) {
  if (!py::isinstance<py::float_>(value) && !py::isinstance<py::int_>(value))
    throw std::invalid_argument("options['" + key + "'] must be a number");
  return value.cast<double>();
}

long integer(const py::handle& value, const std::string& key) {
  if (!py::isinstance<py::int_>(value) || py::isinstance<py::bool_>(value))
    throw std::invalid_argument("options['" + key + "'] must be an integer");
  return value.cast<long>();
}

const std::map<std::string, Setter>& setters() {
  using O = riccati::RiccatiSolverOptions;
  static const std::map<std::string, Setter> table = {
      {"care_method",
       [](O& o, const py::handle& v, const std::string& key) {
         const std::string name = py::str(v).cast<std::string>();
         if (name == "sign-function")
           o.care_method = riccati::CareMethod::SignFunction;
         else if (name == "schur")
           o.care_method = riccati::CareMethod::Schur;
         else if (name == "newton")
           o.care_method = riccati::CareMethod::Newton;
         else
           throw std::invalid_argument("options['" + key + "'] = '" + name +
                                       "'; valid choices: newton, schur, sign-function");
       }},
      {"warm_start",
       [](O& o, const py::handle& v, const std::string& key) {
         if (!py::isinstance<py::bool_>(v)) throw std::invalid_argument("options['" + key + "'] must be True or False");
         o.warm_start = v.cast<bool>() ? riccati::WarmStart::On : riccati::WarmStart::Off;
       }},
      {"decoupling",
       [](O& o, const py::handle& v, const std::string& key) {
         if (!py::isinstance<py::bool_>(v)) throw std::invalid_argument("options['" + key + "'] must be True or False");
         o.decoupling = v.cast<bool>() ? riccati::Decoupling::On : riccati::Decoupling::Off;
       }},
      {"imaginary_axis_tolerance",
       [](O& o, const py::handle& v, const std::string& k) { o.imaginary_axis_tolerance = number(v, k); }},
      {"max_error_estimate",
       [](O& o, const py::handle& v, const std::string& k) { o.max_error_estimate = number(v, k); }},
      {"max_step_s", [](O& o, const py::handle& v, const std::string& k) { o.backward.max_step_s = number(v, k); }},
      {"max_integration_steps",
       [](O& o, const py::handle& v, const std::string& k) { o.backward.max_integration_steps = integer(v, k); }},
      {"relative_tolerance",
       [](O& o, const py::handle& v, const std::string& k) { o.backward.relative_tolerance = number(v, k); }},
      {"absolute_tolerance",
       [](O& o, const py::handle& v, const std::string& k) { o.backward.absolute_tolerance = number(v, k); }},
      {"subinterval_s",
       [](O& o, const py::handle& v, const std::string& k) { o.stepped.subinterval_s = number(v, k); }},
      {"max_subintervals",
       [](O& o, const py::handle& v, const std::string& k) { o.stepped.max_subintervals = integer(v, k); }},
  };
  return table;
}

}  // namespace

riccati::RiccatiSolverOptions solver_options_from_dict(const py::dict& options) {
  riccati::RiccatiSolverOptions out;
  for (const auto& [key_object, value] : options) {
    const std::string key = py::str(key_object).cast<std::string>();
    const auto it = setters().find(key);
    if (it == setters().end()) {
      std::string valid;
      for (const auto& [name, setter] : setters()) valid += (valid.empty() ? "" : ", ") + name;
      throw std::invalid_argument("options: unknown key '" + key + "'; valid keys: " + valid);
    }
    it->second(out, value, key);
  }
  return out;
}

}  // namespace qsddre::python
