// identify: fits the simplified snakeboard model's parameters to the board motion of an LCM log.
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include <CLI/CLI.hpp>
#include <csb/parse_flags.h>


#include "board_trajectory.h"
#include "identify_report.h"
#include "parameter_fit.h"

int main(int argc, char** argv) {
  using namespace csb::identify;
  CLI::App app{"identify: fit m-relative J, Jr, Jw and l of the simplified snakeboard model to a logged run"};
  std::string log_path, out_path, source = "auto";
  FitOptions o;
  double sample_period = 0.002;
  bool quiet = false;
  app.add_option("log", log_path, "lcm-logger log of a run (e.g. a scenario report's run.lcmlog)")->required();
  app.add_option("--out", out_path, "YAML of the fitted parameters (the only file identify writes)")->required();
  app.add_option("--source", source, "board motion from: auto (truth if logged), truth, estimate")
      ->check(CLI::IsMember({"auto", "truth", "estimate"}));
  app.add_option("--mass", o.mass, "total mass m, fixed [kg]")->check(CLI::PositiveNumber);
  app.add_option("--window", o.window_s, "shooting window [s]")->check(CLI::Range(0.1, 20.0));
  app.add_option("--holdout", o.holdout_fraction, "fraction at the end of the log kept for the test")
      ->check(CLI::Range(0.0, 0.9));
  app.add_option("--skip", o.skip_s, "seconds at the start left out")->check(CLI::NonNegativeNumber);
  app.add_option("--sample-period", sample_period, "log samples kept every this many seconds")
      ->check(CLI::Range(1e-4, 0.05));
  app.add_option("--max-iterations", o.max_iterations, "Ceres iterations")->check(CLI::PositiveNumber);
  app.add_option("--prior-sigma", o.prior_sigma, "log-space width of the pull towards the defaults (0: none)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--threads", o.threads, "Ceres threads")->check(CLI::PositiveNumber);
  app.add_flag("--quiet", quiet, "no progress lines");
  if (const int rc = csb::ParseFlags(app, argc, argv); rc >= 0) return rc;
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
  BoardTrajectory trajectory;
  const std::string read_error = ReadBoardTrajectory(log_path, board_source, sample_period, &trajectory);
  if (!read_error.empty()) {
    std::fprintf(stderr, "identify: %s\n", read_error.c_str());
    return 2;
  }
  if (!quiet) {
    std::fprintf(stderr, "identify: %zu samples of %s over %.1f s\n", trajectory.size(), trajectory.channel.c_str(),
                 trajectory.duration());
  }
  const FitResult result = FitParameters(trajectory, o);
  if (!result.error.empty()) {
    std::fprintf(stderr, "identify: %s\n", result.error.c_str());
    return 3;
  }
  std::ofstream out(out_path);
  out << FitYaml(result, o, log_path, trajectory.channel);
  if (!out) {
    std::fprintf(stderr, "identify: cannot write '%s'\n", out_path.c_str());
    return 2;
  }
  std::printf("%swritten: %s\n", FitSummary(result).c_str(), out_path.c_str());
  return 0;
}
