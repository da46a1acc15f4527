// CSV output of a snakeboard run: one header row, then one row per recorded sample.
#pragma once

#include <ostream>

#include "csb/snakeboard/simulation.h"

namespace csb::snakeboard {

inline constexpr char kCsvHeader[] =
    "t,x,y,theta,psi,phi_b,phi_f,xd,yd,thetad,psid,phi_bd,phi_fd,lambda_b,lambda_f,u_psi,u_b,u_f,"
    "kinetic_energy,residual_b,residual_f";

void WriteCsvHeader(std::ostream& out);
void WriteCsvRow(const Parameters& params, const Sample& sample, std::ostream& out);

}  // namespace csb::snakeboard
