// Command-line values of the snakeboard_sim tool and their translation into a SimulationConfig. Kept out of the
// tool's main so tests can check the parsing and the error messages directly.
#pragma once

#include <array>
#include <string>

#include "csb/snakeboard/simulation.h"

namespace csb::snakeboard {

struct SimFlags {
  std::string gait = "drive";  // preset: drive | parking | rotate | drive_literature
  std::string input = "shape";  // torque | shape
  std::string amplitude;        // "A_PSI,A_B,A_F", overrides the preset when set
  std::string frequency;        // "W_PSI,W_B,W_F"
  std::string phase;            // "P_PSI,P_B,P_F"
  std::string initial;          // "x,y,theta,xd,yd,thetad"
  double duration = 20.0;
  double dt = 1e-3;
  double output_period = 0.01;
  Parameters params;            // --m --l --J --Jr --Jw --incline --rolling-resistance --rolling-damping
};

// Parses exactly N comma-separated finite numbers. Returns an error sentence, empty on success.
template <std::size_t N>
std::string ParseNumberList(const std::string& text, const char* what, std::array<double, N>* values);

// Builds the run from the flags: preset first, then explicit values. Returns an error sentence, empty on success.
std::string BuildSimulationConfig(const SimFlags& flags, SimulationConfig* config);

// One-line summary: net displacement, net rotation, worst constraint residual.
std::string SummaryLine(const SimulationSummary& summary);

}  // namespace csb::snakeboard
