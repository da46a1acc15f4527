#include "csv_writer.h"

#include <cstdio>

namespace csb::snakeboard {

void WriteCsvHeader(std::ostream& out) { out << kCsvHeader << '\n'; }

void WriteCsvRow(const Parameters& params, const Sample& sample, std::ostream& out) {
  double values[21];
  int n = 0;
  values[n++] = sample.t;
  for (int i = 0; i < 6; ++i) values[n++] = sample.state.q[i];
  for (int i = 0; i < 6; ++i) values[n++] = sample.state.qd[i];
  values[n++] = sample.acc.lambda[0];
  values[n++] = sample.acc.lambda[1];
  for (int i = 0; i < 3; ++i) values[n++] = sample.torque[i];
  values[n++] = KineticEnergy(params, sample.state);
  values[n++] = sample.residual[0];
  values[n++] = sample.residual[1];
  char field[32];
  for (int i = 0; i < n; ++i) {
    std::snprintf(field, sizeof(field), "%.10g", values[i]);
    out << field << (i + 1 < n ? ',' : '\n');
  }
}

}  // namespace csb::snakeboard
