// snakeboard_sim: runs the simplified snakeboard under a sinusoidal gait, writes a CSV and optionally a PNG of
// the path (paper Fig. 4). Usage and conventions: docs/snakeboard.md.
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>

#include <csb/parse_flags.h>

#include "csv_writer.h"
#include "plot_runner.h"
#include "sim_flags.h"

namespace sb = csb::snakeboard;

int main(int argc, char** argv) {
  CLI::App app{"Simplified snakeboard (Ostrowski) under a sinusoidal gait"};
  sb::SimFlags flags;
  std::string csv_path, plot_path, python = CSB_PLOT_PYTHON, plot_script = CSB_PLOT_SCRIPT;
  app.add_option("--gait", flags.gait, "drive | parking | rotate | drive_literature")->capture_default_str();
  app.add_option("--input", flags.input, "torque | shape")->capture_default_str();
  app.add_option("--a", flags.amplitude, "amplitudes A_PSI,A_B,A_F [rad or N m]");
  app.add_option("--w", flags.frequency, "frequencies W_PSI,W_B,W_F [rad/s]");
  app.add_option("--phase", flags.phase, "phases P_PSI,P_B,P_F [rad]");
  app.add_option("--duration", flags.duration, "simulated time [s]")->capture_default_str();
  app.add_option("--dt", flags.dt, "RK4 step [s]")->capture_default_str();
  app.add_option("--output-period", flags.output_period, "time between CSV rows [s]")->capture_default_str();
  app.add_option("--m", flags.params.m, "mass [kg]")->capture_default_str();
  app.add_option("--l", flags.params.l, "centre-to-axle distance [m]")->capture_default_str();
  app.add_option("--J", flags.params.J, "board yaw inertia [kg m^2]")->capture_default_str();
  app.add_option("--Jr", flags.params.Jr, "rotor yaw inertia [kg m^2]")->capture_default_str();
  app.add_option("--Jw", flags.params.Jw, "axle yaw inertia [kg m^2]")->capture_default_str();
  app.add_option("--incline", flags.params.incline, "slope about world y, +x uphill [rad]")->capture_default_str();
  app.add_option("--rolling-resistance", flags.params.rolling_resistance,
                 "rolling resistance Crr of the wheels, a fraction of each axle's load (0: lossless)")
      ->capture_default_str();
  app.add_option("--rolling-damping", flags.params.rolling_damping,
                 "speed-proportional wheel loss [1/s] (a straight coast: g Crr + b v)")
      ->capture_default_str();
  app.add_option("--initial", flags.initial, "x,y,theta,xd,yd,thetad");
  app.add_option("--csv", csv_path, "CSV output path");
  app.add_option("--plot", plot_path, "PNG of the path (runs the matplotlib script)");
  app.add_option("--python", python, "interpreter with matplotlib")->capture_default_str();
  app.add_option("--plot-script", plot_script, "plot script")->capture_default_str();
  if (const int rc = csb::ParseFlags(app, argc, argv); rc >= 0) return rc;

  sb::SimulationConfig config;
  if (std::string error = sb::BuildSimulationConfig(flags, &config); !error.empty()) {
    std::cerr << "snakeboard_sim: " << error << '\n';
    return 2;
  }
  if (!plot_path.empty() && csv_path.empty()) csv_path = plot_path + ".csv";
  std::ofstream csv;
  if (!csv_path.empty()) {
    csv.open(csv_path);
    if (!csv) {
      std::cerr << "snakeboard_sim: cannot write " << csv_path << '\n';
      return 2;
    }
    sb::WriteCsvHeader(csv);
  }
  const auto record = [&](const sb::Sample& sample) {
    if (csv.is_open()) sb::WriteCsvRow(config.params, sample, csv);
  };
  const sb::SimulationSummary summary = sb::Simulate(config, record);
  csv.close();
  std::cout << sb::SummaryLine(summary) << '\n';
  if (summary.status != sb::Status::kOk) {
    std::cerr << "snakeboard_sim: " << summary.message << '\n';
    return 1;
  }
  if (!plot_path.empty()) {
    if (std::string error = sb::RunPlotScript(python, plot_script, csv_path, plot_path, config.params.l); !error.empty()) {
      std::cerr << "snakeboard_sim: " << error << '\n';
      return 1;
    }
  }
  return 0;
}
