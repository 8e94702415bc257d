#include "fix_softbond_bonds.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "modify.h"
#include "output.h"
#include "physics/bond_strength_rng.h"
#include "softbond_private_access.h"
#include "update.h"

namespace softbond {
namespace {

constexpr double kStateSent = -1.0;    // moved to another rank with its owner atom
constexpr double kReachMargin = 1.01;  // ghost cutoff over the longest bond: one step's overshoot

int packed_size(int bonds) { return 1 + bonds * BondStore::kPackedDoubles; }

}  // namespace

FixSoftbondBonds *FixSoftbondBonds::find(LAMMPS_NS::LAMMPS *lmp) {
  const int f = lmp->modify->find_fix(kId);
  return f < 0 ? nullptr : dynamic_cast<FixSoftbondBonds *>(lmp->modify->fix[f]);
}

FixSoftbondBonds *FixSoftbondBonds::ensure(LAMMPS_NS::LAMMPS *lmp) {
  if (FixSoftbondBonds *store = find(lmp)) return store;
  char id[] = "softbond_bonds", group[] = "all", style[] = "softbond/bonds";
  char *args[] = {id, group, style};
  lmp->modify->add_fix(3, args);
  return find(lmp);
}

FixSoftbondBonds *FixSoftbondBonds::require(LAMMPS_NS::LAMMPS *lmp, const char *style) {
  FixSoftbondBonds *store = find(lmp);
  if (store && store->configured()) return store;
  std::ostringstream s;
  s << style << ": no pair style with 'cohesion softbond' is defined; define 'pair_style gran "
    << "model pfc/linear ... cohesion softbond' before the run";
  lmp->error->all(FLERR, s.str().c_str());
  return nullptr;
}

FixSoftbondBonds::FixSoftbondBonds(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg) {
  if (narg != 3 || std::strcmp(id, kId) != 0)
    error->all(FLERR,
               "fix softbond/bonds: created by 'pair_style ... cohesion softbond' itself (ID "
               "softbond_bonds, no arguments); bonds are made with fix softbond/install");
  restart_global = 1;
  restart_peratom = 1;
  comm_reverse = 6;
  scalar_flag = 1;
  global_freq = 1;
  extscalar = 0;
  vector_flag = 1;
  size_vector = 3;
  extvector = 0;
  local_flag = 1;
  size_local_cols = kLocalColumns;
  local_freq = 1;
  atom->add_callback(0);
  atom->add_callback(1);
  if (atom->map_style == 0) {  // bonds find their partners by atom ID
    atom->map_style = 1;
    atom->map_init();
    atom->map_set();
  }
}

FixSoftbondBonds::~FixSoftbondBonds() {
  atom->delete_callback(id, 0);
  atom->delete_callback(id, 1);
}

int FixSoftbondBonds::setmask() {
  return LAMMPS_NS::FixConst::PRE_NEIGHBOR | LAMMPS_NS::FixConst::PRE_FORCE |
         LAMMPS_NS::FixConst::END_OF_STEP;
}

void FixSoftbondBonds::configure(const BondModelConfig &config) {
  config_ = config;
  configured_ = true;
  uniform_lanes_ = config_.ntypes > 0 && config_.uniform_lanes();
}

void FixSoftbondBonds::require_ready(const char *what) const {
  if (!configured_) {
    std::ostringstream s;
    s << "fix softbond/bonds: " << what << " needs 'pair_style gran model pfc/linear ... "
      << "cohesion softbond' defined before the run";
    error->all(FLERR, s.str().c_str());
  }
}

void FixSoftbondBonds::init() {
  record_breaks_ = modify->n_fixes_style("softbond/cracks") > 0;
  sum_energy_ = modify->n_fixes_style("softbond/energy") > 0;
  int64_t local = store_.size(), total = 0;
  MPI_Allreduce(&local, &total, 1, MPI_LONG_LONG, MPI_SUM, world);
  if (total > 0) require_ready("a run with bonds");
  if (total > 0 && comm->nprocs > 1 && !comm->ghost_velocity)
    error->all(FLERR,
               "fix softbond/bonds: bonds across ranks need the velocities of ghost atoms; add "
               "'communicate single vel yes'");
  bond_reach_m_ = total > 0 ? bond_reach_m() : 0.0;
}

// Longest centre distance any bond reaches before it breaks, over all ranks: d0 + delta_c
// with delta_c = sigma_c (1 + chi)(R1 + R2)/Ebar (Eq. 3), bounded by the largest d0, sigma_c,
// (1 + chi)/Ebar and radius.
double FixSoftbondBonds::bond_reach_m() const {
  double local[3] = {0.0, 0.0, 0.0}, global[3];
  for (int b = 0; b < store_.size(); ++b) {
    local[0] = std::max(local[0], store_.value(field::kRefDistance, b));
    local[1] = std::max(local[1], store_.value(field::kSigmaC, b));
  }
  for (int i = 0; i < atom->nlocal; ++i) local[2] = std::max(local[2], atom->radius[i]);
  MPI_Allreduce(local, global, 3, MPI_DOUBLE, MPI_MAX, world);
  return kReachMargin * (global[0] + global[1] * stretch_per_stress() * 2.0 * global[2]);
}

// Largest (1 + chi)/Ebar over the type pairs [1/Pa].
double FixSoftbondBonds::stretch_per_stress() const {
  double s = 0.0;
  for (int a = 1; a <= config_.ntypes; ++a)
    for (int b = 1; b <= config_.ntypes; ++b) {
      const BondPairParams &q = config_.pair(a, b);
      s = std::max(s, (1.0 + (config_.softening ? q.chi : 0.0)) / q.modulus_Pa);
    }
  return s;
}

void FixSoftbondBonds::expect_install(double gap_factor) {
  require_ready("fix softbond/install");
  double sigma = 0.0, rmax = 0.0, global = 0.0;
  for (int a = 1; a <= config_.ntypes; ++a)
    for (int b = 1; b <= config_.ntypes; ++b) {
      const BondPairParams &q = config_.pair(a, b);
      sigma = std::max(sigma, q.sigma_mean_Pa + kMaxStrengthSigmas * q.sigma_sd_Pa);
    }
  for (int i = 0; i < atom->nlocal; ++i) rmax = std::max(rmax, atom->radius[i]);
  MPI_Allreduce(&rmax, &global, 1, MPI_DOUBLE, MPI_MAX, world);
  const double length = 2.0 * global * (1.0 + 0.5 * gap_factor);
  install_reach_m_ = kReachMargin * (length + sigma * stretch_per_stress() * 2.0 * global);
}

double FixSoftbondBonds::extend_cut_ghost() { return std::max(bond_reach_m_, install_reach_m_); }

void FixSoftbondBonds::post_run() { store_contact_history(); }

void FixSoftbondBonds::setup_pre_neighbor() { refresh(); }
void FixSoftbondBonds::pre_neighbor() { refresh(); }

// Drops broken bonds and bonds that left with their owner, orders the rest by their owner's
// local index (keeping the order within an owner) and finds every partner.
void FixSoftbondBonds::refresh() {
  const int nlocal = atom->nlocal, n = store_.size();
  std::vector<int> owner(n, -1), start(nlocal + 1, 0);
  for (int b = 0; b < n; ++b) {
    if (store_.value(field::kState, b) != kStateBonded) continue;
    const int i = atom->map(store_.tag1(b));
    if (i < 0 || i >= nlocal) continue;  // the owner atom was deleted or lost
    owner[b] = i;
    ++start[i + 1];
  }
  for (int i = 0; i < nlocal; ++i) start[i + 1] += start[i];
  std::vector<int> order(start[nlocal]);
  for (int b = 0; b < n; ++b)
    if (owner[b] >= 0) order[start[owner[b]]++] = b;
  std::vector<int> keep;
  keep.reserve(order.size());
  pairs_.clear();
  int64_t counts[2] = {0, 0};  // bonds, bonds whose partner is gone
  for (const int b : order) {
    const int j = domain->closest_image(owner[b], atom->map(store_.tag2(b)));
    if (j < 0) {
      ++counts[1];
      continue;
    }
    keep.push_back(b);
    pairs_.push_back({owner[b], j});
  }
  store_.select(keep);
  index_owners();
  counts[0] = store_.size();
  int64_t global[2];
  MPI_Allreduce(counts, global, 2, MPI_LONG_LONG, MPI_SUM, world);
  any_bonds_ = global[0] > 0;
  pairs_valid_ = true;
  if (global[1] > 0 && comm->me == 0) {
    std::ostringstream s;
    s << "fix softbond/bonds: step " << update->ntimestep << ": " << global[1]
      << " bond(s) removed: the partner atom no longer exists (left the box or was deleted)";
    error->warning(FLERR, s.str().c_str());
  }
}

// by_owner_ from the store's order (the bonds of an owner are consecutive).
void FixSoftbondBonds::index_owners() {
  by_owner_.clear();
  int most = 0;
  for (int b = 0; b < store_.size(); ++b) {
    auto it = by_owner_.find(store_.tag1(b));
    if (it == by_owner_.end()) it = by_owner_.emplace(store_.tag1(b), std::make_pair(b, 0)).first;
    most = std::max(most, ++it->second.second);
  }
  comm->maxexchange_fix = std::max(comm->maxexchange_fix, packed_size(most));
}

void FixSoftbondBonds::setup_pre_force(int) {
  estimator_.begin_if_armed(atom->nmax);
  compute(0.0);  // a run's set-up evaluation: no increments, as for the point contacts
  if (estimator_.active() && any_bonds_) add_bond_stiffness();
}

void FixSoftbondBonds::pre_force(int) { compute(update->dt); }

template <int... I>
constexpr std::array<FixSoftbondBonds::StepFn, kVariants> FixSoftbondBonds::step_table(
    std::integer_sequence<int, I...>) {
  return {&FixSoftbondBonds::step<I>...};
}

void FixSoftbondBonds::compute(double dt_s) {
  bond_energy_J_ = point_energy_J_ = 0.0;
  if (!any_bonds_) return;
  if (!pairs_valid_)
    error->one(FLERR,
               "fix softbond/bonds: atoms changed ranks since the last neighbour-list build "
               "(a 'run ... pre no' after commands that move atoms?); run with 'pre yes'");
  static constexpr std::array<StepFn, kVariants> steps =
      step_table(std::make_integer_sequence<int, kVariants>());
  ghost_sums_.assign(6 * static_cast<size_t>(atom->nghost), 0.0);
  f_ = atom->f[0];
  torque_ = atom->torque[0];
  nlocal_ = atom->nlocal;
  (this->*steps[config_.variant])(dt_s);
  return_ghost_sums(6);
  if (sum_energy_) sum_energy_now();
}

// -F2 and T1 on the owner, F2 and T2 on the partner (into ghost_sums_ when it is a ghost): the
// one place bond loads reach the atoms. f_, torque_ and nlocal_ are those of this compute().
inline void FixSoftbondBonds::add_loads(int b, const PairLoads &loads) {
  const Pair &p = pairs_[b];
  double *f1 = f_ + 3 * p.i1, *t1 = torque_ + 3 * p.i1;
  double *f2 = p.i2 < nlocal_ ? f_ + 3 * p.i2 : &ghost_sums_[6 * (p.i2 - nlocal_)];
  double *t2 = p.i2 < nlocal_ ? torque_ + 3 * p.i2 : f2 + 3;
  const Vec3 &f = loads.force_on_2_N;
  f1[0] -= f.x, f1[1] -= f.y, f1[2] -= f.z;
  f2[0] += f.x, f2[1] += f.y, f2[2] += f.z;
  t1[0] += loads.torque_1_Nm.x, t1[1] += loads.torque_1_Nm.y, t1[2] += loads.torque_1_Nm.z;
  t2[0] += loads.torque_2_Nm.x, t2[1] += loads.torque_2_Nm.y, t2[2] += loads.torque_2_Nm.z;
}

// Every bond once: the batched elastic step, the scalar step for the lanes it leaves.
template <int Index>
void FixSoftbondBonds::step(double dt_s) {
  const int n = store_.size();
  if (uniform_lanes_)
    for (int l = 0; l < kBatchLanes; ++l) set_lane_constants<Index>(l, config_.pair(1, 1));
  for (int first = 0; first < n; first += kBatchLanes) {
    const int count = std::min(kBatchLanes, n - first);
    if (uniform_lanes_)
      gather<Index, true>(first, count);
    else
      gather<Index, false>(first, count);
    bond_batch_elastic_step<variant_bit(Index, 4), variant_bit(Index, 3), variant_bit(Index, 2),
                            variant_bit(Index, 1), variant_update<Index>()>(
        lanes_, bond_columns(store_, first), dt_s);
    for (int l = 0; l < count; ++l) {
      const int b = first + l;
      if (lanes_.elastic[l])
        add_loads(b, {batch_detail::lane(lanes_.force_on_2_N, l),
                      batch_detail::lane(lanes_.torque_1_Nm, l),
                      batch_detail::lane(lanes_.torque_2_Nm, l)});
      else if (store_.value(field::kState, b) == kStateBonded)
        scalar_step<Index>(b, dt_s);
    }
  }
}

// The type pair's constants of lane l.
template <int Index>
void FixSoftbondBonds::set_lane_constants(int l, const BondPairParams &q) {
  BondLanes &b = lanes_;
  b.modulus_Pa[l] = q.modulus_Pa;
  b.inv_kappa[l] = q.inv_stiffness_ratio;
  b.lambda[l] = q.radius_multiplier;
  if (variant_bit(Index, 4)) b.beta[l] = q.beta;
  if (variant_bit(Index, 2)) b.chi[l] = q.chi;
  if (variant_bit(Index, 1)) b.tan_phi[l] = q.tan_phi;
}

// The particles of bonds first .. first + count - 1 into the lanes; the rest at rest. The
// per-atom arrays are read through their contiguous storage (x[0] + 3 i). Uniform: the lanes'
// constants were set once for the step (every type pair has the same).
template <int Index, bool Uniform>
void FixSoftbondBonds::gather(int first, int count) {
  const double *x = atom->x[0], *v = atom->v[0], *w = atom->omega[0];
  const double *radius = atom->radius;
  const int *type = atom->type;
  BondLanes &b = lanes_;
  for (int l = 0; l < count; ++l) {
    const Pair &p = pairs_[first + l];
    const int i = 3 * p.i1, j = 3 * p.i2;
    for (int a = 0; a < 3; ++a) {
      b.d_m[a][l] = x[j + a] - x[i + a];
      b.v1[a][l] = v[i + a];
      b.v2[a][l] = v[j + a];
      b.w1[a][l] = w[i + a];
      b.w2[a][l] = w[j + a];
    }
    b.rsq_m2[l] = b.d_m[0][l] * b.d_m[0][l] + b.d_m[1][l] * b.d_m[1][l] + b.d_m[2][l] * b.d_m[2][l];
    b.r1_m[l] = radius[p.i1];
    b.r2_m[l] = radius[p.i2];
    if (!Uniform) set_lane_constants<Index>(l, config_.pair(type[p.i1], type[p.i2]));
  }
  for (int l = count; l < kBatchLanes; ++l) b.set_rest(l);
}

// Section and stiffnesses of bond b (the type pair's constants and the two radii).
BondConstants FixSoftbondBonds::constants_of(int b) const {
  const Pair &p = pairs_[b];
  return config_.constants(atom->type[p.i1], atom->type[p.i2], atom->radius[p.i1],
                           atom->radius[p.i2]);
}

// Neutral-plane stretch delta_n = d - d0 of bond b now [m].
double FixSoftbondBonds::stretch_m(int b, const BondHistory &h) const {
  return motion(b, 0.0).distance_m - h.ref_distance_m;
}

PairMotion FixSoftbondBonds::motion(int b, double dt_s) const {
  const Pair &p = pairs_[b];
  double **x = atom->x, **v = atom->v, **w = atom->omega;
  const Vec3 d = minus(vec3(x[p.i2]), vec3(x[p.i1]));
  const double rsq = d.x * d.x + d.y * d.y + d.z * d.z;
  return pair_motion(d, rsq, atom->radius[p.i1], atom->radius[p.i2], vec3(v[p.i1]), vec3(v[p.i2]),
                     vec3(w[p.i1]), vec3(w[p.i2]), dt_s);
}

template <int Index>
void FixSoftbondBonds::scalar_step(int b, double dt_s) {
  const PairMotion m = motion(b, dt_s);
  BondKinematics k;
  store3(m.normal, k.normal);
  k.distance_m = m.distance_m;
  store3(m.dshear_m, k.dshear_m);
  store3(m.dtheta_rad, k.dtheta_rad);
  k.spin_rad = m.spin_rad;
  BondHistory h = store_.history(b);
  const BondConstants c = constants_of(b);
  const BondForces out = variant_bond_step<Index>(c, h, k, config_.rule);
  store_.set_history(b, h);
  if (out.broke == BondBreak::None)
    add_loads(b, pair_loads(m, vec3(out.force_on_2_N), vec3(out.moment_Nm)));
  else
    record_break(b, m, c, h, out);
}

// The loads of bond b on its owner and its partner (a ghost's go back to its owner later),
// through the atoms' contiguous arrays.

void FixSoftbondBonds::record_break(int b, const PairMotion &m, const BondConstants &c,
                                    const BondHistory &h, const BondForces &out) {
  if (!record_breaks_) return;
  const double *x1 = atom->x[pairs_[b].i1];
  BreakEvent e;
  e.step = update->ntimestep;
  e.time_s = update->atime + (update->ntimestep - update->atimestep) * update->dt;
  e.id1 = store_.tag1(b);
  e.id2 = store_.tag2(b);
  e.mode = out.broke == BondBreak::Tensile ? kCrackTensile : kCrackShear;
  store3(m.normal, e.normal);
  store3(axpy(m.arm1_m, m.normal, vec3(x1)), e.position_m);
  e.radius_m = c.radius_m;
  e.sigma_c_Pa = h.sigma_c_Pa;
  e.tau_c_Pa = h.tau_c_Pa;
  e.info = out.info;
  breaks_.push_back(e);
}

std::vector<BreakEvent> FixSoftbondBonds::take_breaks() {
  std::vector<BreakEvent> taken;
  taken.swap(breaks_);
  return taken;
}

// Sums of ghost atoms (width doubles each) to their owners: loads into f and torque (6) or
// stiffnesses into the time-step estimate (2). Collective.
void FixSoftbondBonds::return_ghost_sums(int width) {
  comm_width_ = width;
  comm->reverse_comm_fix(this);
}

int FixSoftbondBonds::pack_reverse_comm(int n, int first, double *buf) {
  const int nlocal = atom->nlocal, w = comm_width_;
  for (int k = 0; k < n; ++k) {
    const double *g = &ghost_sums_[w * (first + k - nlocal)];
    std::copy(g, g + w, buf + w * k);
  }
  return w;
}

void FixSoftbondBonds::unpack_reverse_comm(int n, int *list, double *buf) {
  const int nlocal = atom->nlocal, w = comm_width_;
  for (int k = 0; k < n; ++k) {
    const int j = list[k];
    const double *in = buf + w * k;
    if (j >= nlocal) {
      double *g = &ghost_sums_[w * (j - nlocal)];
      for (int a = 0; a < w; ++a) g[a] += in[a];
    } else if (w == 2) {
      estimator_.add(j, in[0], in[1]);
    } else {
      for (int a = 0; a < 3; ++a) {
        atom->f[j][a] += in[a];
        atom->torque[j][a] += in[3 + a];
      }
    }
  }
}

// Translational and rotational stiffness of every intact bond on both of its atoms.
void FixSoftbondBonds::add_bond_stiffness() {
  const int nlocal = atom->nlocal;
  ghost_sums_.assign(2 * static_cast<size_t>(atom->nghost), 0.0);
  for (int b = 0; b < store_.size(); ++b) {
    if (store_.value(field::kState, b) != kStateBonded) continue;
    const Pair &p = pairs_[b];
    const double r1 = atom->radius[p.i1], r2 = atom->radius[p.i2];
    const BondConstants c = constants_of(b);
    const double kr = std::max(c.bend_Nm_per_rad, c.twist_Nm_per_rad);
    estimator_.add(p.i1, c.kn_N_per_m, kr + c.ks_N_per_m * r1 * r1);
    if (p.i2 < nlocal) {
      estimator_.add(p.i2, c.kn_N_per_m, kr + c.ks_N_per_m * r2 * r2);
    } else {
      double *g = &ghost_sums_[2 * (p.i2 - nlocal)];
      g[0] += c.kn_N_per_m;
      g[1] += kr + c.ks_N_per_m * r2 * r2;
    }
  }
  return_ghost_sums(2);
}

// Elastic energy of the intact bonds after this step's update.
void FixSoftbondBonds::sum_energy_now() {
  for (int b = 0; b < store_.size(); ++b) {
    if (store_.value(field::kState, b) != kStateBonded) continue;
    const BondHistory h = store_.history(b);
    const BondConstants c = constants_of(b);
    const double delta_n = stretch_m(b, h);
    const double force = bond_normal_force_now_N(c, h, delta_n, config_.rule);
    bond_energy_J_ += bond_elastic_energy_J(c, h, delta_n, force);
  }
}

std::pair<int64_t, int64_t> FixSoftbondBonds::census() {
  int64_t local[2] = {0, 0}, global[2];
  for (int b = 0; b < store_.size(); ++b) {
    if (store_.value(field::kState, b) != kStateBonded) continue;
    ++local[0];
    if (store_.value(field::kSoftened, b) != 0.0) ++local[1];
  }
  MPI_Allreduce(local, global, 2, MPI_LONG_LONG, MPI_SUM, world);
  return {global[0], global[1]};
}

std::vector<BondSegment> FixSoftbondBonds::segments() const {
  std::vector<BondSegment> out;
  for (int b = 0; b < store_.size(); ++b)
    if (store_.value(field::kState, b) == kStateBonded) out.push_back(segment(b));
  return out;
}

BondSegment FixSoftbondBonds::segment(int b) const {
  const Pair &p = pairs_[b];
  const BondHistory h = store_.history(b);
  const BondConstants c = constants_of(b);
  const double delta_n = stretch_m(b, h);
  BondSegment s;
  s.id1 = store_.tag1(b);
  s.id2 = store_.tag2(b);
  std::copy(atom->x[p.i1], atom->x[p.i1] + 3, s.x1_m);
  std::copy(atom->x[p.i2], atom->x[p.i2] + 3, s.x2_m);
  s.softened = h.softened;
  const double f_max = h.sigma_c_Pa * c.area_m2;
  s.damage = h.softened != 0.0
                 ? 1.0 - normal_envelope_N(h.delta_max_m, f_max, c.kn_N_per_m, c.chi) / f_max
                 : 0.0;
  s.normal_force_N = bond_normal_force_now_N(c, h, delta_n, config_.rule);
  std::copy(h.shear_force_N, h.shear_force_N + 3, s.shear_force_N);
  std::copy(h.bend_moment_Nm, h.bend_moment_Nm + 3, s.bend_moment_Nm);
  s.twist_moment_Nm = h.twist_moment_Nm;
  s.normal_stress_Pa = bond_normal_stress_Pa(s.normal_force_N, norm3(h.bend_moment_Nm), c.area_m2,
                                             c.radius_m, c.inertia_m4, c.beta);
  s.shear_stress_Pa = shear_stress_Pa(norm3(h.shear_force_N), h.twist_moment_Nm, c.area_m2,
                                      c.radius_m, c.polar_m4, c.beta);
  return s;
}

// ---- installation -------------------------------------------------------------------------

namespace {

// Local and ghost atoms in cubic cells of edge h, for the neighbour search of install().
class CellGrid {
 public:
  CellGrid(double **x, int n, double h) : x_(x), h_(h) {
    for (int a = 0; a < 3; ++a) lo_[a] = HUGE_VAL;
    for (int i = 0; i < n; ++i)
      for (int a = 0; a < 3; ++a) lo_[a] = std::min(lo_[a], x[i][a]);
    cells_.reserve(n);
    for (int i = 0; i < n; ++i) cells_.push_back({key(cell(x[i])), i});
    std::sort(cells_.begin(), cells_.end());
  }
  // Calls visit(j) for every atom j in the 27 cells around atom i.
  template <typename Visit>
  void around(int i, Visit visit) const {
    const std::array<long long, 3> c = cell(x_[i]);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          const long long k = key({c[0] + dx, c[1] + dy, c[2] + dz});
          auto it = std::lower_bound(cells_.begin(), cells_.end(), std::make_pair(k, -1));
          for (; it != cells_.end() && it->first == k; ++it) visit(it->second);
        }
  }

 private:
  std::array<long long, 3> cell(const double *p) const {
    return {static_cast<long long>(std::floor((p[0] - lo_[0]) / h_)) + 1,
            static_cast<long long>(std::floor((p[1] - lo_[1]) / h_)) + 1,
            static_cast<long long>(std::floor((p[2] - lo_[2]) / h_)) + 1};
  }
  static long long key(const std::array<long long, 3> &c) {
    return (c[0] << 42) | (c[1] << 21) | c[2];  // cells < 2^21 per axis
  }
  double **x_;
  double h_;
  double lo_[3];
  std::vector<std::pair<long long, int>> cells_;
};

}  // namespace

int64_t FixSoftbondBonds::install(double gap_factor, uint64_t seed, int groupbit,
                                  double *min_gap_ratio) {
  require_ready("fix softbond/install");
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  double rmax = 0.0;
  for (int i = 0; i < nall; ++i) rmax = std::max(rmax, atom->radius[i]);
  const double reach = 2.0 * rmax * (1.0 + 0.5 * gap_factor);
  int64_t made = 0;
  if (nall > 0 && reach > 0.0) {
    const CellGrid grid(atom->x, nall, reach);
    for (int i = 0; i < nlocal; ++i) {
      if (!(atom->mask[i] & groupbit)) continue;
      std::vector<int> partners;
      grid.around(i, [&](int j) {
        if (atom->tag[j] > atom->tag[i] && (atom->mask[j] & groupbit)) partners.push_back(j);
      });
      std::sort(partners.begin(), partners.end(),
                [&](int a, int b) { return atom->tag[a] < atom->tag[b]; });
      for (const int j : partners) made += try_bond(i, j, gap_factor, seed, min_gap_ratio);
    }
  }
  refresh();
  int64_t total = 0;
  MPI_Allreduce(&made, &total, 1, MPI_LONG_LONG, MPI_SUM, world);
  installed_ += total;
  install_reach_m_ = 0.0;
  bond_reach_m_ = bond_reach_m();
  return total;
}

int64_t FixSoftbondBonds::cut(const std::function<bool(int i, int j)> &cuts) {
  require_ready("fix softbond/notch");
  if (!pairs_valid_) refresh();
  int64_t removed = 0;
  for (int b = 0; b < store_.size(); ++b)
    if (store_.value(field::kState, b) == kStateBonded && cuts(pairs_[b].i1, pairs_[b].i2)) {
      store_.set_state(b, kStateNone);
      ++removed;
    }
  refresh();
  int64_t total = 0;
  MPI_Allreduce(&removed, &total, 1, MPI_LONG_LONG, MPI_SUM, world);
  installed_ -= total;  // a notch is part of the specimen: its bonds count as never installed
  return total;
}

// Bonds i (local) and j (local or ghost, higher ID) if their gap is small enough, j is the
// image of its atom nearest i, and the pair has no bond yet (PFC parallel-bond installation).
bool FixSoftbondBonds::try_bond(int i, int j, double gap_factor, uint64_t seed,
                                double *min_gap_ratio) {
  if (domain->closest_image(i, atom->map(atom->tag[j])) != j) return false;
  const double *xi = atom->x[i], *xj = atom->x[j];
  const Vec3 d = {xj[0] - xi[0], xj[1] - xi[1], xj[2] - xi[2]};
  const double dist = std::sqrt(dot(d, d));
  const double r1 = atom->radius[i], r2 = atom->radius[j], mean_r = 0.5 * (r1 + r2);
  const double gap = dist - r1 - r2;
  *min_gap_ratio = std::min(*min_gap_ratio, gap / mean_r);
  if (gap > gap_factor * mean_r) return false;
  const int id1 = atom->tag[i], id2 = atom->tag[j];
  auto it = by_owner_.find(id1);
  if (it != by_owner_.end())
    for (int b = it->second.first; b < it->second.first + it->second.second; ++b)
      if (store_.tag2(b) == id2) return false;
  const BondPairParams &q = config_.pair(atom->type[i], atom->type[j]);
  const double sigma =
      bond_gaussian_draw(seed, id1, id2, kStreamTensile, q.sigma_mean_Pa, q.sigma_sd_Pa);
  const double tau = bond_gaussian_draw(seed, id1, id2, kStreamShear, q.tau_mean_Pa, q.tau_sd_Pa);
  BondHistory h;
  double n[3];
  store3(scale(1.0 / dist, d), n);
  bond_install(h, dist, n, sigma, tau);
  store_.append(id1, id2, h);
  return true;
}

// ---- migration and restart ----------------------------------------------------------------

// The intact bonds owned by the atom of ID tag, packed from buf[1] on with their count in
// buf[0]; returns the doubles written. mark_sent: they leave with their atom.
int FixSoftbondBonds::pack_bonds_of(int tag, double *buf, bool mark_sent) {
  int k = 0;
  auto it = by_owner_.find(tag);
  if (it != by_owner_.end())
    for (int b = it->second.first; b < it->second.first + it->second.second; ++b) {
      if (store_.value(field::kState, b) != kStateBonded) continue;
      store_.pack(b, buf + 1 + k++ * BondStore::kPackedDoubles);
      if (mark_sent) store_.set_state(b, kStateSent);
    }
  buf[0] = k;
  return packed_size(k);
}

int FixSoftbondBonds::pack_exchange(int i, double *buf) {
  const int m = pack_bonds_of(atom->tag[i], buf, true);
  by_owner_.erase(atom->tag[i]);
  pairs_valid_ = false;
  return m;
}

int FixSoftbondBonds::unpack_exchange(int nlocal, double *buf) {
  const int k = static_cast<int>(buf[0]);
  const int first = store_.size();
  for (int c = 0; c < k; ++c) store_.unpack(buf + 1 + c * BondStore::kPackedDoubles);
  if (k > 0) by_owner_[atom->tag[nlocal]] = {first, k};
  pairs_valid_ = false;
  return packed_size(k);
}

// Intact bonds of the atom of ID tag: first bond, count of bonds to pack.
int FixSoftbondBonds::intact_of(int tag) const {
  auto it = by_owner_.find(tag);
  if (it == by_owner_.end()) return 0;
  int k = 0;
  for (int b = it->second.first; b < it->second.first + it->second.second; ++b)
    k += store_.value(field::kState, b) == kStateBonded;
  return k;
}

int FixSoftbondBonds::size_restart(int i) { return 1 + packed_size(intact_of(atom->tag[i])); }

int FixSoftbondBonds::maxsize_restart() {
  int local = 0, global = 0;
  for (int i = 0; i < atom->nlocal; ++i) local = std::max(local, size_restart(i));
  MPI_Allreduce(&local, &global, 1, MPI_INT, MPI_MAX, world);
  return global;
}

// Per atom: {size of this record, bond count, packed bonds}.
int FixSoftbondBonds::pack_restart(int i, double *buf) {
  buf[0] = 1 + pack_bonds_of(atom->tag[i], buf + 1, false);
  return static_cast<int>(buf[0]);
}

void FixSoftbondBonds::unpack_restart(int nlocal, int nth) {
  const double *record = atom->extra[nlocal];
  int m = 0;
  for (int k = 0; k < nth; ++k) m += static_cast<int>(record[m]);
  unpack_exchange(nlocal, const_cast<double *>(record + m + 1));
}

// Global record: bonds installed so far.
void FixSoftbondBonds::write_restart(FILE *fp) {
  if (comm->me != 0) return;
  const double list[1] = {static_cast<double>(installed_)};
  const int size = sizeof(list);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list, sizeof(double), 1, fp);
}

void FixSoftbondBonds::restart(char *buf) {
  installed_ = static_cast<int64_t>(reinterpret_cast<const double *>(buf)[0]);
}

// The local array is filled only at the steps a dump writes.
void FixSoftbondBonds::setup(int) { fill_local_array(); }

void FixSoftbondBonds::end_of_step() {
  if (update->ntimestep == output->next_dump_any) fill_local_array();
  if (update->ntimestep == access::next_periodic_restart(*output)) store_contact_history();
}

// LIGGGHTS writes the friction history of touching pairs into restart files from per-atom
// arrays that FixContactHistory fills from the neighbour lists in pre_exchange. The
// write_restart command calls it first; the periodic files of 'restart N' are written without
// it, so they would hold the friction history of the last neighbour-list rebuild. Filling the
// arrays here, just before such a file is written, changes nothing else: the pair loop keeps
// using the neighbour lists, and the next rebuild fills the arrays again.
//
// At the end of a run the same copy keeps the friction springs through the commands that
// move atoms between ranks or renumber them before the next run (change_box, displace_atoms,
// delete_atoms): the springs then travel with their atoms, where LIGGGHTS would otherwise
// copy them at the next set-up from the neighbour list by stale local indices.
void FixSoftbondBonds::store_contact_history() {
  for (int f = 0; f < modify->nfix; ++f)
    if (std::strcmp(modify->fix[f]->style, "contacthistory") == 0) modify->fix[f]->pre_exchange();
}

// One row per intact bond: id1, id2, state, softened, damage, Fb_n [N], |Fb_s| [N], |Mb| [N m],
// Mt [N m], sigma [Pa], tau [Pa].
void FixSoftbondBonds::fill_local_array() {
  const std::vector<BondSegment> segs = segments();
  local_rows_.resize(segs.size() * kLocalColumns);
  local_index_.resize(segs.size());
  for (size_t r = 0; r < segs.size(); ++r) {
    const BondSegment &g = segs[r];
    const double row[kLocalColumns] = {
        double(g.id1),     double(g.id2),      kStateBonded,           g.softened,
        g.damage,          g.normal_force_N,   norm3(g.shear_force_N), norm3(g.bend_moment_Nm),
        g.twist_moment_Nm, g.normal_stress_Pa, g.shear_stress_Pa};
    std::copy(row, row + kLocalColumns, &local_rows_[r * kLocalColumns]);
    local_index_[r] = &local_rows_[r * kLocalColumns];
  }
  size_local_rows = static_cast<int>(segs.size());
  array_local = local_index_.empty() ? nullptr : local_index_.data();
}

// Bytes the store holds per bond, over all ranks [B].
double FixSoftbondBonds::compute_scalar() {
  double local[2] = {memory_usage(), double(store_.size())}, global[2];
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, world);
  return global[1] > 0.0 ? global[0] / global[1] : 0.0;
}

// The critical time step of the last run's set-up (doc/model.md §10) [s]: 1 the smaller of
// 2 translational and 3 rotational; 0 before the first run.
double FixSoftbondBonds::compute_vector(int i) { return estimator_.last_s(i); }

// Columns (with their padding), IDs, partner indices and the owner index [B].
double FixSoftbondBonds::memory_usage() {
  const double columns =
      static_cast<double>(store_.capacity()) * kBondHistoryDoubles * sizeof(double);
  const double per_bond = 2 * sizeof(int) + sizeof(Pair);
  const double owners = by_owner_.size() * (sizeof(void *) + 2 * sizeof(int) + sizeof(int) +
                                            sizeof(std::pair<int, int>) + sizeof(void *));
  return columns + per_bond * store_.size() + owners;
}

}  // namespace softbond
