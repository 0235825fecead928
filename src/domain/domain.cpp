/// Domain decomposition with Zoltan RCB: partitioning, migration of particles between ranks and
/// construction of halo plans (ghosts and periodic images).
#include "sisph/domain/domain.hpp"

#include <zoltan.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "sisph/core/error.hpp"
#include "sisph/core/mpi.hpp"

namespace sisph {

namespace {

/// Message tag of migration traffic (the halo uses its own, see halo_impl.hpp).
constexpr int kMigrateTag = 0x5A11;

/// Zoltan global ids are arrays of ZOLTAN_ID_TYPE (unsigned int in Debian's build, i.e. 32 bits):
/// a 64-bit particle gid takes this many entries.
static_assert(sizeof(std::int64_t) % sizeof(ZOLTAN_ID_TYPE) == 0);
constexpr int kGidEntries = static_cast<int>(sizeof(std::int64_t) / sizeof(ZOLTAN_ID_TYPE));

/// Zoltan_Initialize must run once per process, after MPI_Init (done by the caller).
void initialize_zoltan_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    float version = 0;
    if (Zoltan_Initialize(0, nullptr, &version) != ZOLTAN_OK)
      throw RunError("Zoltan_Initialize failed");
  });
}

void check_zoltan(int err, const char* what) {
  if (err != ZOLTAN_OK && err != ZOLTAN_WARN)
    throw RunError(std::string("Zoltan: ") + what + " failed (error code " + std::to_string(err) +
                   ")");
}

template <class A>
using value_of = typename std::remove_reference_t<A>::value_type;

/// Bytes one particle occupies when every field is packed.
template <int D>
std::size_t bytes_per_particle(Particles<D>& ps) {
  std::size_t b = 0;
  ps.for_each_field([&b](auto& a) {
    using T = value_of<decltype(a)>;
    static_assert(halo_detail::is_bitwise_v<T>, "particle fields must be trivially copyable");
    b += sizeof(T);
  });
  return b;
}

/// Byte count as an MPI count; larger messages are refused rather than truncated.
int mpi_count(std::size_t bytes) {
  if (bytes > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw RunError("domain: message of " + std::to_string(bytes) +
                   " bytes exceeds the MPI count limit");
  return static_cast<int>(bytes);
}

template <int D>
std::string format_vec(const Vec<D>& x) {
  std::ostringstream s;
  s.precision(17);
  s << '(';
  for (int k = 0; k < D; ++k) s << (k ? ", " : "") << x[k];
  s << ')';
  return s.str();
}

// ---- Zoltan callbacks; `data` is the Particles<D> being partitioned. ----

template <int D>
int zoltan_num_obj(void* data, int* ierr) {
  *ierr = ZOLTAN_OK;
  return static_cast<int>(static_cast<Particles<D>*>(data)->n_owned);
}

template <int D>
void zoltan_obj_list(void* data, int num_gid, int num_lid, ZOLTAN_ID_PTR gids, ZOLTAN_ID_PTR lids,
                     int wdim, float* wgts, int* ierr) {
  const auto& ps = *static_cast<Particles<D>*>(data);
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    // The 64-bit gid is split over kGidEntries ids; Zoltan only compares them for identity.
    std::memcpy(gids + i * static_cast<std::size_t>(num_gid), &ps.gid[i], sizeof(std::int64_t));
    lids[i * static_cast<std::size_t>(num_lid)] = static_cast<ZOLTAN_ID_TYPE>(i);
    if (wdim == 1) wgts[i] = ps.load[i];
  }
  *ierr = ZOLTAN_OK;
}

template <int D>
int zoltan_num_geom(void* /*data*/, int* ierr) {
  *ierr = ZOLTAN_OK;
  return D;
}

template <int D>
void zoltan_geom_multi(void* data, int /*num_gid*/, int num_lid, int num_obj,
                       ZOLTAN_ID_PTR /*gids*/, ZOLTAN_ID_PTR lids, int num_dim, double* geom,
                       int* ierr) {
  const auto& ps = *static_cast<Particles<D>*>(data);
  for (int j = 0; j < num_obj; ++j) {
    const auto i = static_cast<std::size_t>(lids[static_cast<std::size_t>(j * num_lid)]);
    for (int k = 0; k < num_dim; ++k) geom[j * num_dim + k] = ps.x[i][k];
  }
  *ierr = ZOLTAN_OK;
}

}  // namespace

template <int D>
struct Domain<D>::Impl {
  MPI_Comm comm = MPI_COMM_NULL;  ///< the caller's communicator (not owned)
  int rank = 0;
  int size = 1;
  DomainParams params;
  Box<D> box;                      ///< domain box [m]
  Vec<D> length;                   ///< box extent [m]; the period along periodic axes
  std::array<bool, D> periodic{};  ///< periodic axes
  Zoltan_Struct* zz = nullptr;     ///< owned; destroyed with the Domain
  bool partitioned = false;        ///< Zoltan holds cuts (some migrate() saw particles)
  bool migrated = false;           ///< migrate() ran at least once
  int repartitions = 0;
  std::vector<Box<D>> sub;  ///< every rank's RCB box clipped to the domain box [m]
  std::vector<int> procs;   ///< scratch for Zoltan_LB_Box_Assign (one entry per rank)

  Impl() = default;
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  // Here rather than in ~Domain so that a constructor failing after Zoltan_Create still frees it.
  ~Impl() {
    if (zz != nullptr) Zoltan_Destroy(&zz);
  }

  std::array<std::int64_t, 2 * D> removed{};  ///< by the last migrate(), all ranks (per side)

  void wrap_and_check(Particles<D>& ps);
  [[nodiscard]] int owner_of(const Vec<D>& x) const;
  void partition(Particles<D>& ps, std::vector<int>& dest);
  void update_subdomains();
  void exchange(Particles<D>& ps, const std::vector<int>& dest) const;
  static void sort_by_gid(Particles<D>& ps);
};

template <int D>
Domain<D>::Domain(MPI_Comm comm, const DomainParams& params) : impl_(std::make_unique<Impl>()) {
  auto& m = *impl_;
  m.comm = comm;
  m.rank = comm_rank(comm);
  m.size = comm_size(comm);
  m.params = params;
  for (int k = 0; k < D; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    m.box.lo[k] = params.lo[ku];
    m.box.hi[k] = params.hi[ku];
    m.periodic[ku] = params.periodic[ku];
    if (!(params.hi[ku] > params.lo[ku]) || !std::isfinite(params.hi[ku] - params.lo[ku]))
      throw InputError("domain: the box must satisfy lo < hi along every axis (axis " +
                       std::to_string(k) + ": lo = " + std::to_string(params.lo[ku]) +
                       ", hi = " + std::to_string(params.hi[ku]) + ")");
  }
  if (!(params.imbalance_tolerance >= 1.0))
    throw InputError("domain: imbalance_tolerance must be >= 1 (got " +
                     std::to_string(params.imbalance_tolerance) + ")");
  m.length = m.box.extent();
  m.sub.assign(static_cast<std::size_t>(m.size), m.box);
  m.procs.resize(static_cast<std::size_t>(m.size));

  initialize_zoltan_once();
  m.zz = Zoltan_Create(comm);
  if (m.zz == nullptr) throw RunError("Zoltan_Create failed");
  // Zoltan's own tolerance is kept well inside ours, so that a fresh partition never triggers a
  // re-partition at the next migrate().
  const double zoltan_tol = std::max(1.001, 1.0 + 0.25 * (params.imbalance_tolerance - 1.0));
  const std::string gid_entries = std::to_string(kGidEntries);
  const std::pair<const char*, std::string> settings[] = {
      {"DEBUG_LEVEL", "0"},
      {"LB_METHOD", "RCB"},
      {"LB_APPROACH", "REPARTITION"},
      {"KEEP_CUTS", "1"},  // needed by Point_Assign, Box_Assign and RCB_Box
      {"RCB_REUSE", "1"},  // previous cuts as the initial guess: less data movement
      {"NUM_GID_ENTRIES", gid_entries},
      {"NUM_LID_ENTRIES", "1"},
      {"OBJ_WEIGHT_DIM", "1"},  // each particle's `load`
      // Export lists name only the objects that move. (PARTS, the complete list, fails with
      // ZOLTAN_MEMERR on a rank without objects when the decomposition does not change.)
      {"RETURN_LISTS", "EXPORT"},
      {"IMBALANCE_TOL", std::to_string(zoltan_tol)},
  };
  for (const auto& [name, value] : settings)
    check_zoltan(Zoltan_Set_Param(m.zz, name, value.c_str()), name);
  Zoltan_Set_Num_Obj_Fn(m.zz, &zoltan_num_obj<D>, nullptr);
  Zoltan_Set_Num_Geom_Fn(m.zz, &zoltan_num_geom<D>, nullptr);
}

template <int D>
Domain<D>::~Domain() = default;

template <int D>
const std::array<std::int64_t, 2 * D>& Domain<D>::last_removed() const {
  return impl_->removed;
}
template <int D>
int Domain<D>::repartition_count() const {
  return impl_->repartitions;
}
template <int D>
const Box<D>& Domain<D>::box() const {
  return impl_->box;
}
template <int D>
const Box<D>& Domain<D>::subdomain() const {
  return impl_->sub[static_cast<std::size_t>(impl_->rank)];
}
template <int D>
MPI_Comm Domain<D>::comm() const {
  return impl_->comm;
}

template <int D>
void Domain<D>::Impl::wrap_and_check(Particles<D>& ps) {
  // Wrap only coordinates outside [lo, hi): a coordinate inside is kept bit for bit.
  std::int64_t bad_gid = std::numeric_limits<std::int64_t>::max();
  int bad = 0;
  const bool remove = params.outflow == DomainParams::Outflow::Remove;
  std::vector<std::size_t> leaving;  // owned fluid particles to remove, in index order
  removed.fill(0);
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    Vec<D>& x = ps.x[i];
    bool non_finite = false;
    int side = -1;  // the first side it lies outside of
    for (int k = 0; k < D; ++k) {
      const double lo = box.lo[k];
      const double hi = box.hi[k];
      if (!std::isfinite(x[k])) {
        non_finite = true;
      } else if (periodic[static_cast<std::size_t>(k)]) {
        if (x[k] < lo || x[k] >= hi) {
          double y = std::fmod(x[k] - lo, length[k]);
          if (y < 0) y += length[k];
          x[k] = lo + y;
          // lo + y may round up to hi when y is a hair below the period.
          if (x[k] >= hi) x[k] = lo;
        }
      } else if (side < 0 && (x[k] < lo || x[k] > hi)) {
        side = 2 * k + (x[k] > hi ? 1 : 0);
      }
    }
    if (!non_finite && side >= 0 && remove && ps.kind[i] == Kind::Fluid) {
      leaving.push_back(i);
      ++removed[static_cast<std::size_t>(side)];
    } else if (non_finite || side >= 0) {
      bad = 1;
      bad_gid = std::min(bad_gid, ps.gid[i]);
    }
  }
  if (!leaving.empty()) {
    // Keep the others in their order (the caller's particles hold no ghosts here).
    std::vector<std::uint8_t> keep(ps.n_owned, 1);
    for (const std::size_t i : leaving) keep[i] = 0;
    ps.for_each_field([&](auto& a) {
      std::size_t j = 0;
      for (std::size_t i = 0; i < ps.n_owned; ++i)
        if (keep[i] != 0) a[j++] = a[i];
      a.resize(j);
    });
    ps.n_owned -= leaving.size();
  }
  MPI_Allreduce(MPI_IN_PLACE, removed.data(), 2 * D, MPI_INT64_T, MPI_SUM, comm);
  // Collective: every rank learns whether some rank has a stray particle, and all throw the same
  // error (the one with the smallest gid), so nobody is left waiting in a later collective.
  if (all_max(comm, bad) == 0) return;
  const std::int64_t gid = all_min(comm, bad_gid);
  int holder = size;
  Vec<D> where = Vec<D>::Zero();
  if (bad != 0 && bad_gid == gid) {
    holder = rank;
    for (std::size_t i = 0; i < ps.n_owned; ++i)
      if (ps.gid[i] == gid) where = ps.x[i];
  }
  holder = all_min(comm, holder);
  MPI_Bcast(where.data(), D, MPI_DOUBLE, holder, comm);
  std::ostringstream msg;
  msg << "particle gid " << gid << " at " << format_vec<D>(where) << " is outside the domain box ["
      << format_vec<D>(box.lo) << ", " << format_vec<D>(box.hi)
      << "] along a non-periodic axis (or has a non-finite position)"
      << (remove ? " (domain.outflow: remove drops only fluid particles at finite positions)"
                 : " (domain.outflow: stop)");
  throw RunError(msg.str());
}

template <int D>
int Domain<D>::Impl::owner_of(const Vec<D>& x) const {
  if (size == 1) return 0;
  double c[3] = {0, 0, 0};
  for (int k = 0; k < D; ++k) c[k] = x[k];
  int proc = -1;
  check_zoltan(Zoltan_LB_Point_Assign(zz, c, &proc), "Zoltan_LB_Point_Assign");
  return proc;
}

template <int D>
void Domain<D>::Impl::update_subdomains() {
  if (size == 1) {
    sub.assign(1, box);
    return;
  }
  for (int r = 0; r < size; ++r) {
    int ndim = 0;
    double lo[3];
    double hi[3];
    check_zoltan(Zoltan_RCB_Box(zz, r, &ndim, &lo[0], &lo[1], &lo[2], &hi[0], &hi[1], &hi[2]),
                 "Zoltan_RCB_Box");
    // RCB boxes reach to +-DBL_MAX at the outside; the sub-domain stops at the domain box.
    Box<D>& b = sub[static_cast<std::size_t>(r)];
    for (int k = 0; k < D; ++k) {
      b.lo[k] = std::max(lo[k], box.lo[k]);
      b.hi[k] = std::min(hi[k], box.hi[k]);
    }
  }
}

template <int D>
void Domain<D>::Impl::partition(Particles<D>& ps, std::vector<int>& dest) {
  check_zoltan(Zoltan_Set_Obj_List_Fn(zz, &zoltan_obj_list<D>, &ps), "Zoltan_Set_Obj_List_Fn");
  check_zoltan(Zoltan_Set_Geom_Multi_Fn(zz, &zoltan_geom_multi<D>, &ps),
               "Zoltan_Set_Geom_Multi_Fn");
  check_zoltan(Zoltan_Set_Num_Obj_Fn(zz, &zoltan_num_obj<D>, &ps), "Zoltan_Set_Num_Obj_Fn");
  int changes = 0;
  int num_gid = 0;
  int num_lid = 0;
  int num_import = 0;
  int num_export = 0;
  ZOLTAN_ID_PTR import_gids = nullptr;
  ZOLTAN_ID_PTR import_lids = nullptr;
  ZOLTAN_ID_PTR export_gids = nullptr;
  ZOLTAN_ID_PTR export_lids = nullptr;
  int* import_procs = nullptr;
  int* import_parts = nullptr;
  int* export_procs = nullptr;
  int* export_parts = nullptr;
  const int err = Zoltan_LB_Partition(zz, &changes, &num_gid, &num_lid, &num_import, &import_gids,
                                      &import_lids, &import_procs, &import_parts, &num_export,
                                      &export_gids, &export_lids, &export_procs, &export_parts);
  // The export lists name the new owner of every local object that moves; `dest` is this rank
  // for the others. Zoltan's split (not Point_Assign) decides, because it may divide particles
  // lying exactly on a cut.
  const bool ok = err == ZOLTAN_OK || err == ZOLTAN_WARN;
  if (ok) {
    for (int j = 0; j < num_export; ++j)
      dest[static_cast<std::size_t>(export_lids[static_cast<std::size_t>(j * num_lid)])] =
          export_procs[j];
  }
  Zoltan_LB_Free_Part(&import_gids, &import_lids, &import_procs, &import_parts);
  Zoltan_LB_Free_Part(&export_gids, &export_lids, &export_procs, &export_parts);
  // The callbacks must not keep a pointer to the caller's particles beyond this call.
  Zoltan_Set_Obj_List_Fn(zz, &zoltan_obj_list<D>, nullptr);
  Zoltan_Set_Geom_Multi_Fn(zz, &zoltan_geom_multi<D>, nullptr);
  Zoltan_Set_Num_Obj_Fn(zz, &zoltan_num_obj<D>, nullptr);
  // A Zoltan failure may be local to one rank; all ranks throw so that none is left waiting.
  if (all_min(comm, ok ? 1 : 0) == 0)
    throw RunError("Zoltan: Zoltan_LB_Partition failed on at least one rank (code here: " +
                   std::to_string(err) + ")");
  partitioned = true;
  ++repartitions;
  update_subdomains();
}

template <int D>
void Domain<D>::Impl::exchange(Particles<D>& ps, const std::vector<int>& dest) const {
  const std::size_t n = ps.n_owned;
  const auto P = static_cast<std::size_t>(size);
  std::vector<int> send_count(P, 0);
  for (std::size_t i = 0; i < n; ++i) ++send_count[static_cast<std::size_t>(dest[i])];
  std::vector<int> recv_count(P, 0);
  MPI_Alltoall(send_count.data(), 1, MPI_INT, recv_count.data(), 1, MPI_INT, comm);

  // Stable counting sort by destination: each block keeps the owned-index order.
  std::vector<std::size_t> send_start(P + 1, 0);
  std::vector<std::size_t> recv_start(P + 1, 0);
  for (std::size_t r = 0; r < P; ++r) {
    send_start[r + 1] = send_start[r] + static_cast<std::size_t>(send_count[r]);
    recv_start[r + 1] = recv_start[r] + static_cast<std::size_t>(recv_count[r]);
  }
  std::vector<std::size_t> order(n);
  {
    std::vector<std::size_t> fill(send_start.begin(), send_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) order[fill[static_cast<std::size_t>(dest[i])]++] = i;
  }
  const std::size_t n_new = recv_start[P];

  // One message per neighbour: block r holds its particles field after field.
  const std::size_t bpp = bytes_per_particle(ps);
  std::vector<unsigned char> sbuf(n * bpp);
  std::vector<unsigned char> rbuf(n_new * bpp);
  {
    std::size_t field_off = 0;  // bytes per particle of the fields already packed
    ps.for_each_field([&](auto& a) {
      constexpr std::size_t sz = sizeof(value_of<decltype(a)>);
      for (std::size_t r = 0; r < P; ++r) {
        unsigned char* base =
            sbuf.data() + send_start[r] * bpp + field_off * static_cast<std::size_t>(send_count[r]);
        for (std::size_t j = send_start[r]; j < send_start[r + 1]; ++j)
          std::memcpy(base + (j - send_start[r]) * sz, static_cast<const void*>(&a[order[j]]), sz);
      }
      field_off += sz;
    });
  }

  std::vector<MPI_Request> requests;
  requests.reserve(2 * P);
  for (std::size_t r = 0; r < P; ++r) {
    if (static_cast<int>(r) == rank || recv_count[r] == 0) continue;
    requests.emplace_back();
    MPI_Irecv(rbuf.data() + recv_start[r] * bpp,
              mpi_count(static_cast<std::size_t>(recv_count[r]) * bpp), MPI_BYTE,
              static_cast<int>(r), kMigrateTag, comm, &requests.back());
  }
  for (std::size_t r = 0; r < P; ++r) {
    if (send_count[r] == 0) continue;
    const std::size_t bytes = static_cast<std::size_t>(send_count[r]) * bpp;
    if (static_cast<int>(r) == rank) {
      std::memcpy(rbuf.data() + recv_start[r] * bpp, sbuf.data() + send_start[r] * bpp, bytes);
      continue;
    }
    requests.emplace_back();
    MPI_Isend(sbuf.data() + send_start[r] * bpp, mpi_count(bytes), MPI_BYTE, static_cast<int>(r),
              kMigrateTag, comm, &requests.back());
  }
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
  sbuf = {};

  std::size_t field_off = 0;
  ps.for_each_field([&](auto& a) {
    using T = value_of<decltype(a)>;
    constexpr std::size_t sz = sizeof(T);
    std::vector<T> out(n_new);
    for (std::size_t r = 0; r < P; ++r) {
      const unsigned char* base =
          rbuf.data() + recv_start[r] * bpp + field_off * static_cast<std::size_t>(recv_count[r]);
      for (std::size_t j = recv_start[r]; j < recv_start[r + 1]; ++j)
        std::memcpy(static_cast<void*>(&out[j]), base + (j - recv_start[r]) * sz, sz);
    }
    a.swap(out);
    field_off += sz;
  });
  ps.n_owned = n_new;
}

template <int D>
void Domain<D>::Impl::sort_by_gid(Particles<D>& ps) {
  const std::size_t n = ps.n_owned;
  if (std::is_sorted(ps.gid.begin(), ps.gid.begin() + static_cast<std::ptrdiff_t>(n))) return;
  std::vector<std::size_t> perm(n);
  std::iota(perm.begin(), perm.end(), std::size_t{0});
  // Ties (duplicate gids, which the caller should not have) keep the arrival order.
  std::stable_sort(perm.begin(), perm.end(),
                   [&ps](std::size_t a, std::size_t b) { return ps.gid[a] < ps.gid[b]; });
  ps.for_each_field([&](auto& a) {
    using T = value_of<decltype(a)>;
    std::vector<T> out(n);
    for (std::size_t k = 0; k < n; ++k) out[k] = a[perm[k]];
    a.swap(out);
  });
}

template <int D>
std::vector<char> Domain<D>::partition_state() const {
  const auto& m = *impl_;
  if (!m.partitioned) return {};
  std::vector<char> buf(Zoltan_Serialize_Size(m.zz));
  check_zoltan(Zoltan_Serialize(m.zz, buf.size(), buf.data()), "Zoltan_Serialize");
  return buf;
}

template <int D>
void Domain<D>::restore_partition_state(const std::vector<char>& state, int repartitions) {
  auto& m = *impl_;
  m.repartitions = repartitions;
  const int have = all_min(m.comm, state.empty() ? 0 : 1);
  if (have == 0) return;
  std::vector<char> buf(state);  // Zoltan_Deserialize takes a non-const buffer
  check_zoltan(Zoltan_Deserialize(m.zz, buf.size(), buf.data()), "Zoltan_Deserialize");
  Zoltan_Set_Num_Obj_Fn(m.zz, &zoltan_num_obj<D>, nullptr);
  Zoltan_Set_Num_Geom_Fn(m.zz, &zoltan_num_geom<D>, nullptr);
  m.partitioned = true;
  m.update_subdomains();
}

template <int D>
void Domain<D>::migrate(Particles<D>& particles) {
  auto& m = *impl_;
  particles.drop_ghosts();
  m.wrap_and_check(particles);
  const std::size_t n = particles.n_owned;
  const auto total = all_sum(m.comm, static_cast<std::int64_t>(n));

  std::vector<int> dest(n, m.rank);
  bool repartition = !m.partitioned;
  if (m.partitioned) {
    for (std::size_t i = 0; i < n; ++i) dest[i] = m.owner_of(particles.x[i]);
    // Judge the balance (of the weighted load) the current cuts would give after this migration,
    // so that a drifted load is corrected now rather than one step late.
    std::vector<double> load(static_cast<std::size_t>(m.size), 0.0);
    for (std::size_t i = 0; i < n; ++i)
      load[static_cast<std::size_t>(dest[i])] += particles.load[i];
    MPI_Allreduce(MPI_IN_PLACE, load.data(), m.size, MPI_DOUBLE, MPI_SUM, m.comm);
    const double max_load = *std::max_element(load.begin(), load.end());
    double sum = 0.0;
    for (double l : load) sum += l;
    const double mean = sum / m.size;
    repartition = total > 0 && max_load > m.params.imbalance_tolerance * mean;
  }
  // With no particles anywhere there is nothing to cut; the first migrate() that sees particles
  // partitions. The decision is collective: every input to it was reduced over the ranks.
  if (repartition && total > 0) {
    std::fill(dest.begin(), dest.end(), m.rank);
    m.partition(particles, dest);
  }
  m.exchange(particles, dest);
  Impl::sort_by_gid(particles);
  m.migrated = true;
}

namespace {

/// Image shifts: every combination of {0, -L, +L} along the periodic axes; zero first.
template <int D>
std::vector<Vec<D>> image_shifts(const std::array<bool, D>& periodic, const Vec<D>& length) {
  std::vector<Vec<D>> shifts;
  int combos = 1;
  for (int k = 0; k < D; ++k) combos *= 3;
  for (int c = 0; c < combos; ++c) {
    Vec<D> s = Vec<D>::Zero();
    bool ok = true;
    for (int k = 0, code = c; k < D; ++k, code /= 3) {
      const int digit = code % 3;
      if (digit == 0) continue;
      if (!periodic[static_cast<std::size_t>(k)]) ok = false;
      s[k] = digit == 1 ? -length[k] : length[k];
    }
    if (ok) shifts.push_back(s);
  }
  return shifts;
}

}  // namespace

template <int D>
Halo<D> Domain<D>::build_halo(Particles<D>& particles, const Vec<D>& width) {
  auto& m = *impl_;
  if (!m.migrated) throw std::logic_error("Domain::build_halo called before migrate()");
  if (!(width.array() >= 0).all() || !width.allFinite())
    throw std::invalid_argument("Domain::build_halo: width must be finite and >= 0");
  for (int k = 0; k < D; ++k)
    if (m.periodic[static_cast<std::size_t>(k)] && width[k] >= m.length[k])
      throw std::invalid_argument("Domain::build_halo: width " + std::to_string(width[k]) +
                                  " must be smaller than the periodic length " +
                                  std::to_string(m.length[k]) +
                                  " (only images one period away are made)");
  particles.drop_ghosts();
  const std::size_t n = particles.n_owned;
  if (n > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw RunError("Domain::build_halo: too many owned particles for 32-bit halo indices");

  Halo<D> h;
  h.comm = m.comm;
  h.n_owned_ = n;
  h.send_offsets = {0};
  h.recv_offsets = {0};
  // No cuts means no particle anywhere (see migrate()): the halo is empty on every rank.
  if (!m.partitioned) return h;

  const std::vector<Vec<D>> shifts = image_shifts<D>(m.periodic, m.length);

  std::vector<Box<D>> grown(m.sub.size());
  for (std::size_t r = 0; r < m.sub.size(); ++r) grown[r] = m.sub[r].grown(width);
  // Box_Assign only proposes candidate ranks; the exact test is grown[r].contains(). The query
  // is padded so that rounding in Zoltan's comparison can never drop a rank the test accepts.
  double scale = 0;
  for (int k = 0; k < D; ++k)
    scale = std::max({scale, std::abs(m.box.lo[k]), std::abs(m.box.hi[k]), m.length[k]});
  const Vec<D> pad = width.array() + 1e-9 * scale;

  struct Item {
    int rank;
    std::int32_t index;
    std::int32_t shift;
  };
  std::vector<Item> items;
  double lo3[3] = {0, 0, 0};
  double hi3[3] = {0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t si = 0; si < shifts.size(); ++si) {
      const Vec<D> y = particles.x[i] + shifts[si];
      if (si != 0) {
        // Only images whose box reaches into the domain can be anybody's ghost.
        bool near = true;
        for (int k = 0; k < D; ++k)
          if (shifts[si][k] != 0 && (y[k] < m.box.lo[k] - pad[k] || y[k] > m.box.hi[k] + pad[k]))
            near = false;
        if (!near) continue;
      }
      int nprocs = 1;
      if (m.size == 1) {
        m.procs[0] = 0;
      } else {
        for (int k = 0; k < D; ++k) {
          lo3[k] = y[k] - pad[k];
          hi3[k] = y[k] + pad[k];
        }
        check_zoltan(Zoltan_LB_Box_Assign(m.zz, lo3[0], lo3[1], lo3[2], hi3[0], hi3[1], hi3[2],
                                          m.procs.data(), &nprocs),
                     "Zoltan_LB_Box_Assign");
      }
      for (int j = 0; j < nprocs; ++j) {
        const int r = m.procs[static_cast<std::size_t>(j)];
        if (si == 0 && r == m.rank) continue;  // the particle itself, not a ghost
        if (!grown[static_cast<std::size_t>(r)].contains(y)) continue;
        items.push_back({r, static_cast<std::int32_t>(i), static_cast<std::int32_t>(si)});
      }
    }
  }

  // Group by destination rank, keeping owned-index (then shift) order inside each group.
  const auto P = static_cast<std::size_t>(m.size);
  std::vector<int> send_count(P, 0);
  for (const Item& it : items) ++send_count[static_cast<std::size_t>(it.rank)];
  std::vector<int> recv_count(P, 0);
  MPI_Alltoall(send_count.data(), 1, MPI_INT, recv_count.data(), 1, MPI_INT, m.comm);
  std::vector<int> start(P + 1, 0);
  for (std::size_t r = 0; r < P; ++r) start[r + 1] = start[r] + send_count[r];
  h.send_index.resize(items.size());
  std::vector<Vec<D>> send_shift(items.size());
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (const Item& it : items) {
      const auto slot = static_cast<std::size_t>(fill[static_cast<std::size_t>(it.rank)]++);
      h.send_index[slot] = it.index;
      send_shift[slot] = shifts[static_cast<std::size_t>(it.shift)];
    }
  }
  for (std::size_t r = 0; r < P; ++r) {
    if (send_count[r] > 0) {
      h.send_ranks.push_back(static_cast<int>(r));
      h.send_offsets.push_back(start[r + 1]);
    }
    if (recv_count[r] > 0) {
      h.recv_ranks.push_back(static_cast<int>(r));
      h.recv_offsets.push_back(h.recv_offsets.back() + recv_count[r]);
    }
  }
  h.n_ghost_ = static_cast<std::size_t>(h.recv_offsets.back());

  // Ghosts arrive by source rank, each source in its send order.
  particles.resize(n + h.n_ghost_);
  particles.for_each_field([&h](auto& a) { h.gather(a); });
  h.exchange(send_shift, h.ghost_shift, true);
  for (std::size_t g = 0; g < h.n_ghost_; ++g) particles.x[n + g] += h.ghost_shift[g];
  return h;
}

template class Domain<2>;
template class Domain<3>;

}  // namespace sisph
