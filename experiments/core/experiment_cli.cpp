#include "experiments/core/experiment_cli.hpp"

#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <sstream>

#include "experiments/core/command_line.hpp"
#include "experiments/core/experiment_output.hpp"
#include "experiments/core/plugin_arguments.hpp"
#include "experiments/core/readings.hpp"
#include "models/control/controller_registry.hpp"
#include "solvers/ode/integrator.hpp"
#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"
#include "solvers/riccati/solver_registry.hpp"

namespace qsddre::experiments {
namespace {

template <class RegistryT>
std::string listing(const RegistryT& registry) {
  std::ostringstream os;
  for (const auto& name : registry.names()) os << "  " << name << "  " << registry.description(name) << "\n";
  return os.str();
}

std::string riccati_listing() {
  const auto& registry = riccati::riccati_solver_registry();
  std::ostringstream os;
  for (const auto& name : registry.names()) {
    os << "  " << name << "  " << registry.description(name) << "\n";
    std::string keys;
    for (const auto& key : registry.option_keys(name)) keys += (keys.empty() ? "" : ", ") + key;
    if (!keys.empty()) os << "      --solver-option keys: " << keys << "\n";
  }
  return os.str();
}

std::string registered_plugins(bool experiment_flags = true) {
  const auto flags = [&](const char* names) { return experiment_flags ? std::string(" (") + names + ")" : ""; };
  return "Registered finite-horizon Riccati solvers" + flags("--solver, --translation-solver, --orientation-solver") +
         ":\n" + riccati_listing() + "Registered integrators" + flags("--integrator") + ":\n" +
         listing(ode::integrator_registry()) + "Registered controllers" + flags("--controller") + ":\n" +
         listing(control::controller_registry());
}

std::string readings_listing() {
  std::ostringstream os;
  for (const auto& r : readings()) os << "  " << r.name << "  (" << r.controller << ") " << r.description << "\n";
  return os.str();
}

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ",") + s;
  return out;
}

/// An unknown name given on the command line names the flag (not the scenario key).
template <class RegistryT>
void check_flag(std::string_view flag, const std::string& name, const RegistryT& registry) {
  if (!name.empty() && !registry.contains(name))
    throw InputError(std::string(flag) + ": " + registry.unknown_name_message(name));
}

/// The scenario --help describes: the one --scenario names on this command
/// line, else the default.
std::string scenario_help(int argc, char** argv, std::filesystem::path file) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--scenario" && i + 1 < argc) file = argv[i + 1];
    if (a.rfind("--scenario=", 0) == 0) file = a.substr(11);
  }
  std::ostringstream os;
  os << "Scenario " << file.string() << ":\n";
  try {
    const Scenario s = load_scenario(file);
    os << "  " << s.name << ": " << s.description << "\n  controllers " << joined(s.controllers) << "; tf_s "
       << s.final_time_s << ", control " << s.control_rate_hz << " Hz, log " << s.log_rate_hz << " Hz, integrator "
       << s.integrator << "; SDDRE solvers " << s.controller.sddre.translation_solver << " / "
       << s.controller.sddre.orientation_solver << "; target (" << s.target.position_m.transpose() << ") m"
       << (s.controller.pitch_override.enabled ? "; pitch override" : "")
       << (s.variants.empty() ? "" : "; variants " + joined(s.variants)) << "\n";
  } catch (const InputError& e) {
    os << "  cannot be loaded: " << e.what() << "\n";
  }
  return os.str();
}

}  // namespace

std::string registered_plugins_help(bool experiment_flags) {
  return registered_plugins(experiment_flags);
}

void apply_overrides(const ExperimentOptions& o, Scenario& s) {
  const auto& solvers = riccati::riccati_solver_registry();
  check_flag("--solver", o.solver, solvers);
  check_flag("--translation-solver", o.translation_solver, solvers);
  check_flag("--orientation-solver", o.orientation_solver, solvers);
  check_flag("--integrator", o.integrator, ode::integrator_registry());
  for (const auto& c : o.controllers) check_flag("--controller", c, control::controller_registry());
  for (const auto& v : o.variants) {
    const Reading* reading = find_reading(v);
    if (reading == nullptr)
      throw InputError("--variant: unknown reading \"" + v + "\"; valid choices: " + reading_names());
    reading->apply(s.controller);
    s.variants.push_back(v);
  }
  if (!o.solver.empty()) s.controller.sddre.translation_solver = s.controller.sddre.orientation_solver = o.solver;
  if (!o.translation_solver.empty()) s.controller.sddre.translation_solver = o.translation_solver;
  if (!o.orientation_solver.empty()) s.controller.sddre.orientation_solver = o.orientation_solver;
  if (!o.integrator.empty()) s.integrator = o.integrator;
  if (!o.controllers.empty()) s.controllers = o.controllers;
  validate_names(s, "after command-line overrides");
  for (const auto& text : o.solver_options) {
    try {
      s.solver_option_settings.push_back(riccati::parse_solver_option(text));
    } catch (const std::invalid_argument& e) {
      throw InputError(std::string("--solver-option: ") + e.what());
    }
  }
  apply_solver_option_settings(s, o.solver_options.empty() ? "after command-line overrides" : "--solver-option");
}

int run_experiment_main(int argc, char** argv, const ExperimentSpec& spec, const ExperimentRun& run, std::ostream& out,
                        std::ostream& err) {
  if (const auto exit_code = load_plugins(argc, argv, spec.name, err)) return *exit_code;
  ExperimentOptions options;
  options.out_dir = std::filesystem::path("results") / spec.name;
  options.scenario_file =
      builtin_scenario_directory() / (spec.default_scenario.empty() ? spec.name + ".json" : spec.default_scenario);
  bool no_plots = false;

  CLI::App app(spec.description, spec.name);
  app.add_option("--out", options.out_dir, "output directory")->capture_default_str();
  app.add_option("--scenario", options.scenario_file, "scenario JSON file")->capture_default_str();
  app.add_option("--solver", options.solver, "Riccati solver of both SDDRE subsystems (default: the scenario's)");
  app.add_option("--translation-solver", options.translation_solver, "Riccati solver of the translation subsystem");
  app.add_option("--orientation-solver", options.orientation_solver, "Riccati solver of the orientation subsystem");
  app.add_option("--integrator", options.integrator, "plant integrator (default: the scenario's)");
  app.add_option("--controller", options.controllers, "controller to fly (repeatable; default: the scenario's list)");
  app.add_option("--variant", options.variants, "reading of the paper to fly (repeatable; listed below)");
  add_solver_option_flag(app, options.solver_options, "both SDDRE solvers");
  app.add_flag("--quick", options.quick, "cheaper variant (used in CI)");
  app.add_flag("--no-plots", no_plots, "do not run gnuplot");
  app.footer(scenario_help(argc, argv, options.scenario_file) + registered_plugins() +
             "Readings of the paper (--variant, scenario key \"variants\"):\n" + readings_listing());
  if (const auto exit_code = parse_experiment_command_line(app, argc, argv, spec.name, options.out_dir, out, err))
    return *exit_code;
  options.plots = !no_plots;

  Scenario scenario;
  try {
    scenario = load_scenario(options.scenario_file);
    const std::string hash = file_fnv1a64(options.scenario_file);
    for (const char* paper : {"regulation.json", "cobra.json"})
      if (hash == file_fnv1a64(builtin_scenario_directory() / paper)) options.paper_scenario = true;
    apply_overrides(options, scenario);
    if (options.quick && spec.make_quick) spec.make_quick(scenario);
  } catch (const InputError& e) {
    err << spec.name << ": " << e.what() << "\n";
    return kExitBadInput;
  }

  err << spec.name << ": scenario=" << options.scenario_file.string() << " out=" << options.out_dir.string()
      << " controllers=" << joined(scenario.controllers)
      << " translation_solver=" << scenario.controller.sddre.translation_solver
      << " orientation_solver=" << scenario.controller.sddre.orientation_solver << " integrator=" << scenario.integrator
      << " tf_s=" << scenario.final_time_s << " control_rate_hz=" << scenario.control_rate_hz
      << " log_rate_hz=" << scenario.log_rate_hz
      << (scenario.variants.empty() ? "" : " variants=" + joined(scenario.variants)) << (options.quick ? " quick" : "")
      << "\n";

  std::vector<std::string> command_line(argv, argv + argc);
  try {
    ExperimentOutput result = run(scenario, options);
    out << result.table.markdown();
    for (const auto& note : result.notes) out << "\n" << note << "\n";
    Provenance provenance{spec.name, command_line, 0};
    provenance.scenario_file = options.scenario_file.string();
    provenance.scenario_fnv1a64 = file_fnv1a64(options.scenario_file);
    write_experiment_output(options.out_dir, result, provenance, options.plots, err);
    err << spec.name << ": results in " << options.out_dir.string() << "/\n";
  } catch (const std::exception& e) {
    err << spec.name << ": run failed: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

void quarter_rate_quick(Scenario& scenario) {
  scenario.control_rate_hz = 250.0;
  scenario.log_rate_hz = 50.0;
}

}  // namespace qsddre::experiments
