// A controller variant tracking a joint reference on any robot from a URDF file: the robot with
// the paper's actuators per joint (PaperActuatorsAndGains), the closed loop of CONTROL.md 6,
// then the log, a figure of the tracking errors, the controller's diagram and the RMS per joint.
//   build/examples/urdf_tracking --urdf models/three_link_arm.urdf --variant AF_DSMC_DF
//                                --trajectory sine --duration 10 --out out/three_link
// --nominal-urdf gives the controller another model than the plant's (a robustness test);
// --engine simbody runs plant and model on Simbody instead of the Featherstone engine.
// Exit code: 0 tracked, 1 diverged, 2 bad input (one line naming the culprit).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "blocks/trajectories/csv_joint_trajectory.h"
#include "blocks/trajectories/sine_trajectory.h"
#include "blocks/trajectories/waypoint_trajectory.h"
#include "diagrams/params_files.h"
#include "examples/common/command_line.h"
#include "examples/common/external_tools.h"
#include "examples/common/text_output.h"
#include "multibody/urdf_loader.h"

using namespace blocksim;
namespace fs = std::filesystem;

namespace {

// sine: every joint A sin(ω t) about the start pose q0 = 0; waypoints: q0 → q0 + a → q0 − a → q0
// over the run, a = (A, −A, A, …); otherwise a CSV file of t, q1 … qn.
std::unique_ptr<JointTrajectory> MakeReference(const std::string& kind, int n, double amplitude,
                                               double omega, double duration) {
  if (kind == "sine")
    return std::make_unique<SineTrajectory>(Vector::Constant(n, amplitude), omega);
  if (kind == "waypoints") {
    Vector step(n);
    for (int j = 0; j < n; ++j) step[j] = j % 2 == 0 ? amplitude : -amplitude;
    const Vector zero = Vector::Zero(n);
    return std::make_unique<WaypointTrajectory>(
        std::vector<double>{0, duration / 3, 2 * duration / 3, duration},
        std::vector<Vector>{zero, step, -step, zero});
  }
  if (kind == "circle") {
    throw std::invalid_argument(
        "--trajectory circle: the circle is for the paper's planar 2-link arm (see "
        "circle_tracking); here use sine, waypoints or a CSV file");
  }
  if (fs::path(kind).extension() != ".csv") {
    throw std::invalid_argument("--trajectory '" + kind +
                                "': expected sine, waypoints or a .csv file");
  }
  auto csv = std::make_unique<CsvJointTrajectory>(kind);
  if (csv->num_joints() != n) {
    throw std::invalid_argument("'" + kind + "' has " + std::to_string(csv->num_joints()) +
                                " joints (q1 ...), the robot " + std::to_string(n));
  }
  return csv;
}

// Tracking error of each joint against t: errors.csv (t, e1 … en, from the log's q_j and qd_j)
// and errors.png drawn from it. Gnuplot reads only these columns: parsing the whole log (every
// estimate at 1 kHz) took it longer than the run itself.
bool DrawErrors(const fs::path& out, const Log& tracking, int n, const std::string& title) {
  Log errors_log;
  errors_log.column_names = JointColumns({"e"}, n);
  errors_log.times = tracking.times;
  std::vector<std::pair<int, int>> columns;  // (q_j, qd_j)
  for (int j = 1; j <= n; ++j) {
    columns.emplace_back(tracking.ColumnIndex("q" + std::to_string(j)),
                         tracking.ColumnIndex("qd" + std::to_string(j)));
  }
  for (std::size_t k = 0; k < tracking.num_samples(); ++k) {
    for (const auto& [q, qd] : columns)
      errors_log.values.push_back(tracking.value(k, q) - tracking.value(k, qd));
  }
  const fs::path errors = out / "errors.csv";
  WriteCsv(errors.string(), {&errors_log});
  const fs::path script = out / "errors.gp";
  std::ostringstream gp;
  gp << "set terminal pngcairo noenhanced size 1000," << 250 + 150 * n << "\nset output '"
     << (out / "errors.png").string()
     << "'\nset datafile separator ','\nset key autotitle columnheader\nset multiplot layout " << n
     << ",1 title '" << title << "'\nset grid\nset autoscale xfix\n";
  for (int j = 1; j <= n; ++j) {
    gp << "set ylabel 'e" << j << " [rad]'\n"
       << (j == n ? "set xlabel 't [s]'\n" : "") << "plot '" << errors.string()
       << "' using 1:" << j + 1 << " with lines lw 1.5 title 'q" << j << " - qd" << j << "'\n";
  }
  gp << "unset multiplot\n";
  WriteFileAtomically(script, gp.str());
  if (DrawFigure(script, out / "errors.png")) return true;
  std::fprintf(stderr, "warning: could not draw %s (gnuplot '%s')\n",
               (out / "errors.png").string().c_str(), script.string().c_str());
  return false;
}

struct Settings {
  std::string urdf, nominal_urdf, variant = "AF_DSMC_DF", trajectory = "sine",
                                  out = "out/urdf_tracking", params, engine;
  double duration = 10, amplitude = 0.005, omega = 1.2566;
  bool print_params = false;
};

void AddOptions(CommandLine& app, Settings& s) {
  app.Add("--urdf", s.urdf, "the robot (URDF file); gravity along -z").Required();
  app.Add("--nominal-urdf", s.nominal_urdf, "the controller's model (default: the plant's file)");
  app.Add("--variant", s.variant, JoinNames(VariantNames())).ShowDefault();
  app.Add("--trajectory", s.trajectory, "sine | waypoints | FILE.csv (t, q1 ... qn[, dq1 ... dqn])")
      .ShowDefault();
  app.Add("--duration", s.duration, "simulated time after the 2 s pre-roll [s]")
      .Check(cli::kPositive)
      .ShowDefault();
  app.Add("--amplitude", s.amplitude, "sine amplitude, or waypoint step, per joint [rad]")
      .Check(cli::kFinite)
      .ShowDefault();
  app.Add("--frequency", s.omega, "sine frequency [rad/s]").Check(cli::kPositive).ShowDefault();
  app.Add("--out", s.out, "output folder").ShowDefault();
  app.Add("--engine", s.engine,
          "the dynamics of plant and model: " + JoinNames(EngineNames()) +
              " (default: the params file's plant.engine, else featherstone)");
  app.Add("--params", s.params,
          "the robot's actuators, gains and run options (YAML; default: the .yaml beside "
          "the URDF file, if there is one)");
  app.AddFlag("--print-params", s.print_params,
              "write the parameters in force as YAML to stdout and exit");
}

// The paper's actuators and gains on every joint, with the robot's own file over them (the
// one given, else the one beside the URDF, if any), and --engine over the file's. `s.params` is
// set to the file read.
RobotParams ParamsInForce(Settings& s, const RobotDescription& robot,
                          const RobotDescription& nominal) {
  if (s.params.empty() && fs::exists(RobotParamsPathFor(s.urdf)))
    s.params = RobotParamsPathFor(s.urdf);
  RobotParams params;
  if (s.params.empty()) {
    params.setup = PaperActuatorsAndGains(robot, nominal);
  } else {
    params = ReadRobotParams(s.params, robot, nominal);
  }
  if (!s.engine.empty()) UseEngine(params.setup, nominal, ParseEngine(s.engine));
  return params;
}

// Runs and reports; the exit code: 0 tracked, 1 diverged.
int Track(const Settings& s, const RobotDescription& robot, const RobotParams& params) {
  const Variant variant = ParseVariant(s.variant);
  const int n = robot.num_joints();
  auto reference = MakeReference(s.trajectory, n, s.amplitude, s.omega, s.duration);
  const fs::path out(s.out);
  fs::create_directories(out);
  // The controller's picture (the same wiring the run uses).
  const fs::path dot = out / "controller.dot";
  WriteFileAtomically(dot, MakeController(variant, params.setup.controller)->GetGraphvizString());
  for (const fs::path& svg : DrawDiagrams({dot}))
    std::fprintf(stderr, "warning: could not draw %s (dot)\n", svg.string().c_str());

  const ClosedLoopRun r =
      RunRobotTracking(params.setup, variant, std::move(reference), s.duration, params.run);
  const std::string log = (out / "log.csv").string();
  WriteCsv(log, {&r.tracking, &r.estimates});
  DrawErrors(out, r.tracking, n, robot.name + ", " + s.variant + ", " + s.trajectory);

  std::printf("%s (%d joints), %s, %s for %g s:\n", robot.name.c_str(), n, s.variant.c_str(),
              s.trajectory.c_str(), s.duration);
  std::printf("  actuators and gains: %s\n",
              s.params.empty() ? "the paper's on every joint (no params file)" : s.params.c_str());
  std::printf("  dynamics: %s engine\n", NameOf(EngineNames(), params.setup.plant.engine));
  const auto joints = robot.movable_joints();
  for (int j = 0; j < n; ++j) {
    std::printf("  %-12s RMS error %.4e rad, max %.4e rad\n", joints[j]->name.c_str(), r.rms_rad[j],
                r.max_abs_error_rad[j]);
  }
  std::printf("  %lld derivative evaluations; wrote %s, %s, %s\n",
              static_cast<long long>(r.integrator.derivative_evaluations), log.c_str(),
              (out / "errors.png").string().c_str(), dot.string().c_str());
  if (r.diverged) std::printf("stopped: %s\n", r.stop_reason.c_str());
  return r.diverged ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  CommandLine app("blocksim example: AF_DSMC tracking on a robot from a URDF file");
  Settings s;
  AddOptions(app, s);
  if (const auto exit_code = app.Parse(argc, argv)) return *exit_code;
  try {
    ParseVariant(s.variant);  // bad names before anything is loaded or written
    if (!s.engine.empty()) ParseEngine(s.engine);
    const RobotDescription robot = LoadUrdf(s.urdf);
    const RobotDescription nominal = s.nominal_urdf.empty() ? robot : LoadUrdf(s.nominal_urdf);
    PrintWarnings(robot.warnings);
    if (!s.nominal_urdf.empty()) PrintWarnings(nominal.warnings);
    const RobotParams params = ParamsInForce(s, robot, nominal);
    if (s.print_params) {
      std::fputs(RobotParamsYaml(params).c_str(), stdout);
      return 0;
    }
    return Track(s, robot, params);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
