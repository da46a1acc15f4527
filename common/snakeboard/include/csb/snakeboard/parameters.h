// Physical parameters of the simplified (Ostrowski) snakeboard: a board with two steerable axles and a rotor that
// stands for the rider's torso. Defaults are the documented values of the simplified model; every field can be
// overridden. SI units throughout.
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
};

// Empty when the parameters are usable (finite, positive inertias and length, |incline| < pi/2); otherwise a
// sentence naming the bad field.
std::string ValidateParameters(const Parameters& params);

}  // namespace csb::snakeboard
