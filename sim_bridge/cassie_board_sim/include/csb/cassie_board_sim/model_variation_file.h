// A model variation as a small YAML file (scenario --variation FILE, sim_bridge --variation FILE), and as JSON for
// reports. Every key is optional (left out: as in the scene); an unknown key, a value that is not a number of the
// right shape or one out of ModelVariation's ranges is refused naming the file, the key and the reason.
//
//   seed: 12                       # informational: the draw it came from (scenario --randomize)
//   body_mass_scale: {pelvis: 1.2} # robot body -> factor on mass and inertia
//   pelvis_com_offset: [0.02, 0, 0]
//   motor_torque_scale: [0.9, 0.9, 0.9, 0.9, 0.9, 0.9, 0.9, 0.9, 0.9, 0.9]
//   joint_damping_scale: 1.5
//   joint_friction_scale: 0.7
//   spring_stiffness_scale: 0.9
//   pad_friction: 0.6
//   board_mass: 4.2
//   pad_offset: 0.003
//   rolling_resistance: 0.008
//   gyro_bias: [0.003, -0.004, 0.008]
//   motor_encoder_offset: [10 numbers]
//   joint_encoder_offset: [6 numbers]
//   transport_delay: 0.0015        # s
#pragma once

#include <cstdint>
#include <string>

#include "csb/cassie_board_sim/model_variation.h"

namespace csb {

// Throws csb::ConfigError ("FILE: KEY: reason"). `seed` (may be null) gets the file's seed key, 0 without one.
ModelVariation LoadModelVariationFile(const std::string& path, uint64_t* seed = nullptr);
// The same from text; `source` names it in errors.
ModelVariation ParseModelVariation(const std::string& text, const std::string& source, uint64_t* seed = nullptr);

// The YAML text of `v` with every value it sets (a draw sets all), `seed` first when non-zero. Loads back to `v`
// to the last digit printed (17 significant digits).
std::string ModelVariationYaml(const ModelVariation& v, uint64_t seed);
// The same values as a JSON object (metrics.json's "variation").
std::string ModelVariationJson(const ModelVariation& v, uint64_t seed);

}  // namespace csb
