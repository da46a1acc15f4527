// Physical parameters of the simplified (Ostrowski) snakeboard: a board with two steerable axles and a rotor that
// stands for the rider's torso. Defaults are the documented values of the simplified model, which is lossless;
// the wheels' losses (a real board's, or the MuJoCo scene's Crr 0.005) are set explicitly or loaded from a
// coast-down fit (tools/identify --coast). Every field can be overridden. SI units throughout.
#pragma once

#include <string>

#include <csb/geometry.h>

namespace csb::snakeboard {

struct Parameters {
  double m = 6.0;         // total mass m_s + m_r [kg]
  double l = 0.2;         // distance from the board centre to each axle [m]
  double J = 0.016;       // board yaw inertia about its centre [kg m^2]
  double Jr = 0.072;      // rotor (rider torso) yaw inertia [kg m^2]
  double Jw = 0.0013;     // yaw inertia of each axle / foot pad [kg m^2]
  double g = kGravity;    // gravity [m/s^2]
  double incline = 0.0;   // ground slope alpha about the world y axis [rad]; world +x points uphill (eq. 26)
  // Rolling resistance Crr: each axle is resisted along its rolling direction by Crr times its share of the
  // normal load, m g cos(alpha) / 2, smoothed near zero rolling speed (dynamics.h, kRollingSmoothingSpeed).
  double rolling_resistance = 0.0;
  // Speed-proportional loss [1/s]: each axle is resisted by (m / 2) rolling_damping times its rolling speed
  // (wheel bearings); a straight coast decelerates at g Crr + rolling_damping v.
  double rolling_damping = 0.0;
};

// Empty when the parameters are usable (finite, positive inertias and length, |incline| < pi/2, rolling_resistance
// in [0, 0.1], rolling_damping >= 0); otherwise a
// sentence naming the bad field.
std::string ValidateParameters(const Parameters& params);

}  // namespace csb::snakeboard
