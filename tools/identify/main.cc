// identify: fits the simplified snakeboard model's parameters to the board motion of an LCM log: the inertias and
// axle distance from a ride, or the board's rolling losses from a coast-down (--coast).
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <csb/parse_flags.h>
#include <csb/snakeboard/parameters_yaml.h>


#include "board_trajectory.h"
#include "coast_fit.h"
#include "identify_report.h"
#include "parameter_fit.h"

namespace {

int Write(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) {
    std::fprintf(stderr, "identify: cannot write '%s'\n", path.c_str());
    return 2;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace csb::identify;
  CLI::App app{"identify: fit m-relative J, Jr, Jw and l of the simplified snakeboard model to a logged run, or "
               "the board's rolling losses to a coast-down (--coast)"};
  std::string log_path, coast_path, out_path, source = "auto";
  FitOptions o;
  CoastOptions coast;
  double sample_period = 0.002;
  bool quiet = false, no_damping = false;
  app.add_option("log", log_path, "lcm-logger log of a run (e.g. a scenario report's run.lcmlog)");
  app.add_option("--coast", coast_path, "fit the rolling losses to this coast-down log instead (scenario `coast`)");
  app.add_option("--out", out_path, "YAML of the fitted parameters (the only file identify writes)")->required();
  app.add_option("--source", source, "board motion from: auto (truth if logged), truth, estimate")
      ->check(CLI::IsMember({"auto", "truth", "estimate"}));
  app.add_option("--mass", o.mass, "total mass m, fixed [kg]")->check(CLI::PositiveNumber);
  app.add_option("--window", o.window_s, "shooting window [s]")->check(CLI::Range(0.1, 20.0));
  app.add_option("--holdout", o.holdout_fraction, "fraction at the end of the log kept for the test")
      ->check(CLI::Range(0.0, 0.9));
  app.add_option("--skip", o.skip_s, "seconds at the start left out (default 0; --coast: 1)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--sample-period", sample_period, "log samples kept every this many seconds")
      ->check(CLI::Range(1e-4, 0.05));
  app.add_option("--max-iterations", o.max_iterations, "Ceres iterations")->check(CLI::PositiveNumber);
  app.add_option("--prior-sigma", o.prior_sigma, "log-space width of the pull towards the defaults (0: none)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--threads", o.threads, "Ceres threads")->check(CLI::PositiveNumber);
  app.add_option("--slope", coast.slope, "--coast: the floor's slope along the direction of travel, rad, uphill "
                                         "positive (default 0)")
      ->check(CLI::Range(-0.2, 0.2));
  app.add_option("--min-speed", coast.min_speed, "--coast: the fit ends where the speed falls below this, m/s")
      ->check(CLI::Range(0.01, 2.0));
  app.add_flag("--no-damping", no_damping, "--coast: fit the rolling resistance alone (rolling damping 0)");
  app.add_option("--until", coast.until_s, "--coast: the fit ends here at the latest, s from the log's start")
      ->check(CLI::PositiveNumber);
  std::string base_path, losses_path;
  app.add_option("--losses", losses_path, "the board's rolling losses (an identify --coast YAML), held fixed in the "
                                          "fit of the inertias");
  app.add_option("--base", base_path, "--coast: an earlier fit (YAML) whose parameters the output carries, with the "
                                      "losses replaced");
  app.add_flag("--quiet", quiet, "no progress lines");
  if (const int rc = csb::ParseFlags(app, argc, argv); rc >= 0) return rc;
  if (log_path.empty() == coast_path.empty()) {
    std::fprintf(stderr, "identify: give a ride's log, or --coast with a coast-down's log (one of the two)\n");
    return 2;
  }
  if (!losses_path.empty()) {
    if (!coast_path.empty()) {
      std::fprintf(stderr, "identify: --losses goes with a ride's log, not with --coast\n");
      return 2;
    }
    csb::snakeboard::Parameters losses;
    if (const std::string error = csb::snakeboard::LoadParametersYaml(losses_path, &losses); !error.empty()) {
      std::fprintf(stderr, "identify: --losses: %s\n", error.c_str());
      return 2;
    }
    o.rolling_resistance = losses.rolling_resistance;
    o.rolling_damping = losses.rolling_damping;
  }
  std::optional<csb::snakeboard::Parameters> base;
  if (!base_path.empty()) {
    if (coast_path.empty()) {
      std::fprintf(stderr, "identify: --base goes with --coast\n");
      return 2;
    }
    base.emplace();
    if (const std::string error = csb::snakeboard::LoadParametersYaml(base_path, &*base); !error.empty()) {
      std::fprintf(stderr, "identify: --base: %s\n", error.c_str());
      return 2;
    }
  }
  // Refused before the fit, not after minutes of it.
  const size_t slash = out_path.find_last_of('/');
  const std::string out_dir = slash == std::string::npos ? "." : out_path.substr(0, slash + 1);
  if (access(out_dir.c_str(), W_OK) != 0) {
    std::fprintf(stderr, "identify: cannot write '%s': no writable folder '%s'\n", out_path.c_str(), out_dir.c_str());
    return 2;
  }
  o.progress = !quiet;
  o.prediction.step = sample_period;

  const BoardSource board_source = source == "truth"      ? BoardSource::kGroundTruth
                                   : source == "estimate" ? BoardSource::kBoardState
                                                          : BoardSource::kAuto;
  const std::string& path = coast_path.empty() ? log_path : coast_path;
  BoardTrajectory trajectory;
  const std::string read_error = ReadBoardTrajectory(path, board_source, sample_period, &trajectory);
  if (!read_error.empty()) {
    std::fprintf(stderr, "identify: %s\n", read_error.c_str());
    return 2;
  }
  if (!quiet) {
    std::fprintf(stderr, "identify: %zu samples of %s over %.1f s\n", trajectory.size(), trajectory.channel.c_str(),
                 trajectory.duration());
  }
  if (!coast_path.empty()) {
    coast.skip_s = app.count("--skip") ? o.skip_s : 1.0;
    coast.fit_damping = !no_damping;
    const CoastResult result = FitCoastDown(trajectory, coast);
    if (!result.error.empty()) {
      std::fprintf(stderr, "identify: %s: %s\n", path.c_str(), result.error.c_str());
      return 2;
    }
    if (const int rc = Write(out_path, CoastYaml(result, coast, path, trajectory.channel, base)); rc != 0) return rc;
    std::printf("%swritten: %s\n", CoastSummary(result).c_str(), out_path.c_str());
    return 0;
  }
  const FitResult result = FitParameters(trajectory, o);
  if (!result.error.empty()) {
    std::fprintf(stderr, "identify: %s\n", result.error.c_str());
    return 3;
  }
  if (const int rc = Write(out_path, FitYaml(result, o, log_path, trajectory.channel)); rc != 0) return rc;
  std::printf("%swritten: %s\n", FitSummary(result).c_str(), out_path.c_str());
  return 0;
}
