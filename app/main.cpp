// The hydrolink command line: `run` simulates a world, `info` describes it, `parameters` prints
// the parameter tables, `render` draws a run's frames, `view` plays them in the browser.
// Exit codes: 0 success, 2 bad input, 3 the simulation diverged, 128 + the signal (130 for
// SIGINT, 143 for SIGTERM) when a signal stopped the run (summary and checkpoint written).
#include "hydrolink/driver/build.hpp"
#include "hydrolink/driver/progress.hpp"
#include "hydrolink/driver/run.hpp"
#include "hydrolink/input_error.hpp"
#include "hydrolink/io/output_error.hpp"
#include "hydrolink/scene/load_world.hpp"
#include "hydrolink/sph/time_step.hpp"
#include "info.hpp"
#include "parameters.hpp"
#include "render.hpp"
#include "view.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <CLI/CLI.hpp>

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>

namespace {

constexpr int kBadInput = 2;
constexpr int kDiverged = 3;
constexpr int kOutputFailed = 4;

// Set by SIGINT / SIGTERM; the run stops at the end of its current step. A lock-free atomic is
// what a signal handler may touch.
std::atomic<bool> g_interrupt{false};
std::atomic<int> g_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);

extern "C" void on_stop_signal(int signal) {
  g_signal.store(signal);
  g_interrupt.store(true);
}

// CLI::PositiveNumber's message prints its range with the largest double in full (300 digits).
const CLI::Validator kPositive(
    [](std::string &text) -> std::string {
      double value = 0.0;
      if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value) || value <= 0.0)
        return "must be a positive number, got " + text;
      return {};
    },
    "POSITIVE");

void add_max_particles(CLI::App *command, std::optional<int> &max_particles) {
  command
      ->add_option("--max-particles", max_particles,
                   fmt::format("Most fluid particles the world may hold (default: the world's "
                               "<max_particles>, else {})",
                               hydrolink::scene::WorldConfig{}.max_particles))
      ->check(CLI::Range(1, std::numeric_limits<int>::max()));
}

struct RunArgs {
  std::string world;
  std::optional<int> max_particles;
  std::optional<double> until;
  std::string out = "out";
  int threads = 0;
  bool quiet = false;
  std::optional<double> publish;
  double checkpoint_every = 0.0;
  std::string resume;
  std::optional<int> view;  // port
  std::string view_host = "127.0.0.1";
};

int run_command(const RunArgs &args) {
  using namespace hydrolink;
  if (args.threads > 0) omp_set_num_threads(args.threads);
  const std::filesystem::path out(args.out);
  if (std::filesystem::exists(out) && !std::filesystem::is_directory(out))
    throw InputError(fmt::format("--out {}: exists and is not a directory", args.out));
  const scene::WorldConfig config = scene::load_world(args.world, args.max_particles);
  auto world = driver::build_world(config);
  for (const std::string &w : world->config.warnings) fmt::print(stderr, "warning: {}\n", w);
  driver::RunOptions options;
  options.end_time = args.until.value_or(config.end_time);
  options.out = args.out;
  options.progress = !args.quiet && driver::Progress::stderr_is_terminal();
  options.publish_rate = args.publish.value_or(config.transport.rate);
  options.checkpoint_every = args.checkpoint_every;
  options.resume = args.resume;
  options.interrupt = &g_interrupt;
  std::unique_ptr<io::LiveSink> live;
  if (args.view) {
    live = app::start_live_view(config, args.view_host, *args.view);
    options.live = live.get();
  }
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  const driver::RunTotals t = driver::run(*world, options);
  if (t.interrupted) {
    fmt::print(stderr, "interrupted at t = {:.6f} s: summary and {}/checkpoints/interrupted.bin written\n",
               t.sim_time, args.out);
    return 128 + g_signal.load();
  }
  if (options.progress)
    fmt::print("{} steps to t = {:.4g} s in {:.3g} s (real-time factor {:.3g}), {} frames in {}\n",
               t.steps, t.sim_time, t.wall_time, t.wall_time > 0 ? t.sim_time / t.wall_time : 0.0,
               t.frames, args.out);
  return 0;
}

}  // namespace

// libgomp reads its wait policy once, when it loads, before main. By default a waiting thread
// spins for 300 000 iterations before it sleeps, which is fast on an idle machine; with another
// process busy on one of two cores, the spinning thread holds the core the working one needs,
// and a 2-thread run slowed down 3.8x (docs/reliability.md, "A busy machine"). Unless the user
// chose (OMP_WAIT_POLICY or GOMP_SPINCOUNT), hydrolink runs itself again with a spin of 1000,
// which costs a few per cent on an idle machine. If that fails, it runs on as it is.
void limit_openmp_spinning(char **argv) {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return;
  ::setenv("GOMP_SPINCOUNT", "1000", 1);
  ::execv("/proc/self/exe", argv);
}

int main(int argc, char **argv) {
  limit_openmp_spinning(argv);
  CLI::App app{"hydrolink: SPH fluids coupled with articulated rigid bodies, on SDF worlds"};
  app.require_subcommand(1);

  RunArgs run;
  CLI::App *run_cmd = app.add_subcommand("run", "Simulate a world and write its output");
  run_cmd->add_option("world", run.world, "SDF world file")->required();
  run_cmd
      ->add_option("--until", run.until,
                   "End time in simulated seconds (default: the world's <end_time>)")
      ->check(kPositive);
  run_cmd->add_option("--out", run.out, "Output directory")->capture_default_str();
  run_cmd->add_option("--threads", run.threads, "Worker threads (default: all cores)")
      ->check(kPositive);
  run_cmd->add_flag("--quiet", run.quiet, "No progress line, no closing summary line");
  run_cmd
      ->add_option("--publish", run.publish,
                   "Publish live gz-transport topics this many times per wall-clock second "
                   "(default: the world's <transport><rate>, else off)")
      ->check(kPositive);
  run_cmd
      ->add_option("--checkpoint-every", run.checkpoint_every,
                   "Write the complete state to OUT/checkpoints/ every this many simulated seconds")
      ->check(kPositive);
  run_cmd->add_option("--resume", run.resume,
                      "Continue from a checkpoint of WORLD (frames continue its numbering)");
  add_max_particles(run_cmd, run.max_particles);
  run_cmd
      ->add_option("--view", run.view,
                   fmt::format("Serve a live viewer of the run at http://127.0.0.1:PORT/ "
                               "(PORT default {}; 0: any free one)",
                               hydrolink::app::kDefaultViewPort))
      ->expected(0, 1)
      ->default_str(std::to_string(hydrolink::app::kDefaultViewPort))
      ->check(CLI::Range(0, 65535));
  run_cmd
      ->add_option("--view-host", run.view_host,
                   "Address the live viewer listens on; anything but 127.0.0.1 lets other "
                   "machines watch")
      ->capture_default_str();

  std::string info_world;
  CLI::App *info_cmd =
      app.add_subcommand("info", "Describe a world: particles, parameters, boundaries");
  info_cmd->add_option("world", info_world, "SDF world file")->required();
  std::optional<int> info_max_particles;
  add_max_particles(info_cmd, info_max_particles);

  CLI::App *parameters_cmd = app.add_subcommand(
      "parameters", "Print the parameter tables of every solver and force (Markdown)");

  hydrolink::app::RenderArgs render;
  CLI::App *render_cmd = hydrolink::app::add_render_command(app, render);
  hydrolink::app::ViewArgs view;
  CLI::App *view_cmd = hydrolink::app::add_view_command(app, view);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError &e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kBadInput;
  }
  try {
    if (*run_cmd) return run_command(run);
    if (*render_cmd) return hydrolink::app::render_command(render);
    if (*view_cmd) return hydrolink::app::view_command(view);
    using namespace hydrolink;
    if (*parameters_cmd) {
      app::print_parameter_tables(std::cout);
      return 0;
    }
    auto world = driver::build_world(scene::load_world(info_world, info_max_particles));
    app::print_info(std::cout, *world);
    return 0;
  } catch (const hydrolink::InputError &e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kBadInput;
  } catch (const hydrolink::sph::DivergenceError &e) {
    fmt::print(stderr, "\nerror: {}\n", e.what());
    return kDiverged;
  } catch (const hydrolink::io::OutputError &e) {
    fmt::print(stderr, "\nerror: cannot write the output: {}\n", e.what());
    return kOutputFailed;
  } catch (const std::exception &e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 1;
  }
}
