#include "simulation_detail.hpp"

#include <sys/resource.h>

#include <atomic>
#include <csignal>
#include <map>
#include <string>

#include "sisph/solver/simulation.hpp"

namespace sisph {
namespace {

/// Set by the SIGUSR1 handler (or request_checkpoint), cleared when a checkpoint is taken.
std::atomic<bool> g_checkpoint_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void on_checkpoint_signal(int /*sig*/) { g_checkpoint_requested.store(true); }

/// The first stop signal received (SIGTERM, SIGINT, SIGHUP), 0 before one.
std::atomic<int> g_stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free flag");

/// Asks the run to stop at the end of the current step; a second stop signal ends the process as
/// the signal's default action would (signal and raise are async-signal-safe).
extern "C" void on_stop_signal(int sig) {
  int none = 0;
  if (g_stop_signal.compare_exchange_strong(none, sig)) return;
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

}  // namespace

namespace detail {

StepEvents::StepEvents() {
  PetscClassId cls = 0;
  PetscClassIdRegister("sisph step", &cls);
  PetscLogEventRegister("Neighbours", cls, &neighbours);
  PetscLogEventRegister("Halo", cls, &halo);
  PetscLogEventRegister("PPE rows", cls, &ppe_rows);
  PetscLogEventRegister("Bodies", cls, &bodies);
  PetscLogEventRegister("Probes", cls, &probes);
  PetscLogEventRegister("Output", cls, &output);
}

const StepEvents& step_events() {
  static const StepEvents e;
  return e;
}

PetscLogEvent step_event(const char* name) {
  static std::map<std::string, PetscLogEvent> events;
  static PetscClassId cls = 0;
  if (cls == 0) PetscClassIdRegister("sisph stage", &cls);
  auto [it, fresh] = events.try_emplace(name, 0);
  if (fresh) PetscLogEventRegister(name, cls, &it->second);
  return it->second;
}

double peak_rss_bytes() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_maxrss) * 1024.0;
}

bool take_checkpoint_request() { return g_checkpoint_requested.exchange(false); }

int pending_stop_signal() { return g_stop_signal.load(); }

}  // namespace detail

void install_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = &on_checkpoint_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGUSR1, &sa, nullptr);
  sa.sa_handler = &on_stop_signal;
  for (const int sig : {SIGTERM, SIGINT, SIGHUP}) sigaction(sig, &sa, nullptr);
}

const char* signal_name(int sig) {
  switch (sig) {
    case SIGTERM:
      return "SIGTERM";
    case SIGINT:
      return "SIGINT";
    case SIGHUP:
      return "SIGHUP";
    case SIGUSR1:
      return "SIGUSR1";
    default:
      return "a signal";
  }
}

void request_checkpoint() { g_checkpoint_requested.store(true); }

int run_scene(MPI_Comm comm, const Scene& scene, const RunOptions& options,
              const std::filesystem::path& checkpoint) {
  if (scene.dimension == 2) {
    Simulation<2> sim(comm, scene, options, checkpoint);
    sim.run();
    return sim.stopped_by_signal();
  }
  Simulation<3> sim(comm, scene, options, checkpoint);
  sim.run();
  return sim.stopped_by_signal();
}

}  // namespace sisph
