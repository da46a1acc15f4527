// Runs the matplotlib plot script on a CSV written by snakeboard_sim (the PNG of the board's path, paper Fig. 4).
#pragma once

#include <string>

namespace csb::snakeboard {

// Runs `python script --plot-csv csv --png png --l half_length` without a shell (half_length: centre to axle,
// to draw the board to scale). Returns an error sentence, empty on success.
std::string RunPlotScript(const std::string& python, const std::string& script, const std::string& csv,
                          const std::string& png, double half_length);

}  // namespace csb::snakeboard
