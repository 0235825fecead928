// sisph_bench: times a fixed number of steps of a scene scaled to a particle count.
//   sisph_bench SCENE.yaml --particles N [--steps S] [--warmup W] [--csv FILE] [--set KEY=VALUE]...
//               [PETSc options]
// The scene's spacing is changed so that the particle count is close to N (fluid particles scale
// as d0^-D and wall particles as d0^-(D-1), from the counts at the scene's own spacing), then W
// steps are taken untimed and S steps timed. One CSV row (header first if the file is new) goes
// to FILE, or to stdout without --csv; a readable line goes to stderr. No particle output, no
// probes. `--help` and `--version` print on stdout. Exit status: 0 success, 2 bad input, 3
// run-time failure.
#include <mpi.h>
#include <sys/resource.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "sisph/config/scene_loader.hpp"
#include "sisph/core/error.hpp"
#include "sisph/core/mpi.hpp"
#include "sisph/ppe/ppe_solver.hpp"
#include "sisph/solver/setup.hpp"
#include "sisph/solver/simulation.hpp"

namespace {

constexpr const char* kUsage =
    "usage: sisph_bench SCENE.yaml --particles N [--steps S] [--warmup W] [--csv FILE]\n"
    "                   [--set KEY=VALUE]... [PETSc options]\n"
    "       sisph_bench --help | --version\n";

constexpr const char* kHelp =
    "\n"
    "Times S steps of SCENE.yaml scaled to about N particles (the spacing is changed), after W\n"
    "untimed steps; no particle output, no probes. One CSV row (a header first if the file is\n"
    "new) goes to FILE, or to stdout without --csv; a readable line goes to stderr.\n"
    "\n"
    "options:\n"
    "  --particles N     target particle count (required)\n"
    "  --steps S         timed steps (default 10, at least 1)\n"
    "  --warmup W        untimed steps before them (default 1)\n"
    "  --csv FILE        append the row to FILE (its header must be this version's)\n"
    "  --set KEY=VALUE   override a scene key (dotted path); repeatable\n"
    "  -h, --help        print this help\n"
    "  --version         print the version and the git commit sisph_bench was built from\n"
    "\n"
    "PETSc options (one dash) go to the pressure solver under the prefix ppe_.\n"
    "Exit status: 0 success, 2 bad input, 3 run-time failure.\n";

struct Args {
  std::string scene;
  double particles = 0.0;
  long steps = 10;
  long warmup = 1;
  std::string csv;
  std::vector<std::string> overrides;
  std::vector<char*> petsc_argv;
  std::string print;  ///< --help or --version: print this and exit 0
};

double parse_number(const std::string& opt, const std::string& v) {
  std::size_t used = 0;
  double x = 0.0;
  try {
    x = std::stod(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != v.size() || !(x >= 0.0))
    throw sisph::InputError(opt + " needs a non-negative number, not '" + v + "'\n" + kUsage);
  return x;
}

Args parse_args(int argc, char** argv) {
  Args a;
  a.petsc_argv.push_back(argv[0]);
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    if (s == "--help" || s == "-h") {
      a.print = std::string(kUsage) + kHelp;
      return a;
    }
    if (s == "--version" && i == 1) {
      a.print =
          std::string("sisph_bench ") + sisph::version() + " (git " + sisph::git_commit() + ")\n";
      return a;
    }
    if (s == "--particles" || s == "--steps" || s == "--warmup" || s == "--csv" || s == "--set")
      ++i;  // a value, never an option of ours
  }
  if (argc < 2) throw sisph::InputError(std::string("missing arguments\n") + kUsage);
  a.scene = argv[1];
  for (int i = 2; i < argc; ++i) {
    const std::string s = argv[i];
    if (s == "--particles" || s == "--steps" || s == "--warmup" || s == "--csv" || s == "--set") {
      if (i + 1 >= argc) throw sisph::InputError(s + " needs a value\n" + kUsage);
      const std::string v = argv[++i];
      if (s == "--particles")
        a.particles = parse_number(s, v);
      else if (s == "--steps")
        a.steps = static_cast<long>(parse_number(s, v));
      else if (s == "--warmup")
        a.warmup = static_cast<long>(parse_number(s, v));
      else if (s == "--csv")
        a.csv = v;
      else
        a.overrides.push_back(v);
    } else if (s.rfind("--", 0) == 0) {
      throw sisph::InputError("unknown option '" + s + "'\n" + kUsage);
    } else {
      a.petsc_argv.push_back(argv[i]);
    }
  }
  if (a.particles < 1.0) throw sisph::InputError(std::string("--particles is required\n") + kUsage);
  if (a.steps < 1) throw sisph::InputError(std::string("--steps must be at least 1\n") + kUsage);
  a.petsc_argv.push_back(nullptr);
  return a;
}

/// The spacing d at which fluid (dref/d)^D + wall (dref/d)^(D-1) particles make `target`.
double spacing_for(double dref, double fluid, double wall, int dim, double target) {
  auto count = [&](double s) { return fluid * std::pow(s, dim) + wall * std::pow(s, dim - 1); };
  double lo = 1e-6, hi = 1.0;
  while (count(hi) < target) hi *= 2.0;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (count(mid) < target ? lo : hi) = mid;
  }
  return dref / (0.5 * (lo + hi));
}

double peak_rss_bytes() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_maxrss) * 1024.0;
}

/// The one-minute load average (what `uptime` prints first), or -1 where unavailable.
double load_average() {
  std::ifstream f("/proc/loadavg");
  double l = -1.0;
  if (!(f >> l)) return -1.0;
  return l;
}

std::string host_name() {
  std::array<char, 256> b{};
  if (gethostname(b.data(), b.size() - 1) != 0) return "unknown";
  return b.data();
}

std::vector<double> phase_vector(const sisph::PhaseTimes& t) {
  return {t.neighbours, t.halo,      t.predictor, t.ppe_assembly, t.ppe_setup,
          t.ppe_solve,  t.corrector, t.probes,    t.output};
}
const std::vector<std::string> kPhaseColumns = {"neighbours_s",   "halo_migration_s", "predictor_s",
                                                "ppe_assembly_s", "ppe_setup_s",      "ppe_solve_s",
                                                "corrector_s",    "probes_s",         "output_s"};

struct Row {
  std::vector<std::string> names, values;
  void add(const std::string& n, const std::string& v) {
    names.push_back(n);
    values.push_back(v);
  }
  void add(const std::string& n, double v) {
    char b[64];
    std::snprintf(b, sizeof b, "%.6g", v);
    add(n, std::string(b));
  }
};

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + v[i];
  return s;
}

template <int D>
Row bench(MPI_Comm comm, const sisph::Scene& scene, const Args& args, double rss_before) {
  const int nranks = sisph::comm_size(comm);
  const double load_start = sisph::all_max(comm, load_average());
  sisph::RunOptions opts;
  opts.progress = false;  // no out_dir: no files
  sisph::Simulation<D> sim(comm, scene, opts);
  const sisph::ParticleCounts c = sim.counts();
  for (long s = 0; s < args.warmup; ++s) sim.step();
  const std::vector<double> before = phase_vector(sim.phase_times());
  const std::size_t its_before = sim.ppe_iterations().size();
  const long setups_before = sim.ppe_setups();
  MPI_Barrier(comm);
  const double t0 = MPI_Wtime();
  for (long s = 0; s < args.steps; ++s) sim.step();
  const double wall = MPI_Wtime() - t0;
  const std::vector<double> after = phase_vector(sim.phase_times());

  const auto steps = static_cast<double>(args.steps);
  const auto n = static_cast<double>(c.total());
  const double wall_max = sisph::all_max(comm, wall);
  Row r;
  r.add("dim", std::to_string(D));
  r.add("scene", scene.name);
  r.add("ranks", std::to_string(nranks));
  r.add("particles", std::to_string(c.total()));
  r.add("fluid", std::to_string(c.fluid));
  r.add("spacing", scene.particles.spacing);
  r.add("steps", std::to_string(args.steps));
  r.add("warmup", std::to_string(args.warmup));
  r.add("simulated_time", sim.time());
  r.add("seconds_per_step", wall_max / steps);
  r.add("us_per_particle_step", 1e6 * wall_max / (steps * n));
  // Each phase: the slowest rank's seconds per step; `other` is the untimed rest of the step
  // (free-surface detection, source term, row numbering, dt), slowest rank.
  double timed = 0.0;
  for (std::size_t i = 0; i < after.size(); ++i) {
    const double mine = after[i] - before[i];
    timed += mine;
    r.add(kPhaseColumns[i], sisph::all_max(comm, mine) / steps);
  }
  r.add("bodies_s", "n.a.");
  r.add("contact_s", "n.a.");
  r.add("other_s", sisph::all_max(comm, wall - timed) / steps);
  const auto& its = sim.ppe_iterations();
  double its_sum = 0.0;
  int its_max = 0;
  for (std::size_t i = its_before; i < its.size(); ++i) {
    its_sum += its[i];
    its_max = std::max(its_max, its[i]);
  }
  r.add("ppe_its_mean", its_sum / static_cast<double>(its.size() - its_before));
  r.add("ppe_its_max", std::to_string(its_max));
  r.add("ppe_setups", std::to_string(sim.ppe_setups() - setups_before));
  // Peak resident memory of the largest rank (getrusage), and per particle: that rank's peak
  // times the rank count over the particle count; `_above_start` subtracts what the process held
  // before the simulation was made (MPI, PETSc and the libraries).
  const double rss = peak_rss_bytes();
  const double rss_max = sisph::all_max(comm, rss);
  const double grown_max = sisph::all_max(comm, rss - rss_before);
  r.add("peak_rss_max_rank_bytes", rss_max);
  r.add("bytes_per_particle", rss_max * nranks / n);
  r.add("bytes_per_particle_above_start", grown_max * nranks / n);
  r.add("load1_start", load_start);
  r.add("load1_end", sisph::all_max(comm, load_average()));
  r.add("host", host_name());
  r.add("ppe_solver", sim.solver_description());
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  const int rank = sisph::comm_rank(MPI_COMM_WORLD);
  int status = 0;
  try {
    Args args = parse_args(argc, argv);
    if (!args.print.empty()) {
      if (rank == 0) std::fputs(args.print.c_str(), stdout);
      MPI_Finalize();
      return 0;
    }
    int pargc = static_cast<int>(args.petsc_argv.size()) - 1;
    char** pargv = args.petsc_argv.data();
    sisph::PetscSession petsc(&pargc, &pargv);
    const double rss_before = peak_rss_bytes();
    // Counts at the scene's own spacing (with the overrides), then the spacing for the target.
    const sisph::Scene ref = sisph::load_scene(args.scene, args.overrides);
    sisph::ParticleCounts c;
    if (ref.dimension == 2)
      c = sisph::count_particles<2>(MPI_COMM_WORLD,
                                    sisph::generate_particles<2>(MPI_COMM_WORLD, ref));
    else
      c = sisph::count_particles<3>(MPI_COMM_WORLD,
                                    sisph::generate_particles<3>(MPI_COMM_WORLD, ref));
    const double d =
        spacing_for(ref.particles.spacing, static_cast<double>(c.fluid),
                    static_cast<double>(c.wall + c.body), ref.dimension, args.particles);
    char spacing[64];
    std::snprintf(spacing, sizeof spacing, "particles.spacing=%.17g", d);
    std::vector<std::string> overrides = args.overrides;
    overrides.emplace_back(spacing);
    const sisph::Scene scene = sisph::load_scene(args.scene, overrides);
    const Row r = ref.dimension == 2 ? bench<2>(MPI_COMM_WORLD, scene, args, rss_before)
                                     : bench<3>(MPI_COMM_WORLD, scene, args, rss_before);
    if (rank == 0) {
      const std::string header = joined(r.names), line = joined(r.values);
      if (args.csv.empty()) {
        std::printf("%s\n%s\n", header.c_str(), line.c_str());
      } else {
        std::string first;
        {
          std::ifstream in(args.csv);
          std::getline(in, first);
        }
        const bool fresh = first.empty();
        // Rows of another version (other columns) must not go under that file's header.
        if (!fresh && first != header)
          throw sisph::InputError(args.csv + " has other columns than this sisph_bench writes");
        std::ofstream f(args.csv, std::ios::app);
        if (fresh) f << header << "\n";
        f << line << "\n";
        if (!f.good()) throw sisph::RunError("cannot write " + args.csv);
      }
      std::fprintf(stderr, "sisph_bench: %sD %s, %s ranks, %s particles: %s s/step, %s us/pstep\n",
                   r.values[0].c_str(), r.values[1].c_str(), r.values[2].c_str(),
                   r.values[3].c_str(), r.values[9].c_str(), r.values[10].c_str());
    }
  } catch (const sisph::InputError& e) {
    if (rank == 0) std::fprintf(stderr, "sisph_bench: error: %s\n", e.what());
    status = 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sisph_bench: run stopped (rank %d): %s\n", rank, e.what());
    status = 3;
  }
  MPI_Finalize();
  return status;
}
