// fix softbond_bonds all softbond/bonds
//
// The bond store (doc/ARCHITECTURE.md): every softbond parallel bond of the simulation, created
// once by fix softbond/install, computed once per step and per bond, kept with its atoms. Never
// defined by hand: the cohesion softbond model creates it (doc/fix_softbond_bonds.md).
//  - Each bond lives on the rank that owns its lower-ID atom (its owner), in a BondStore
//    (physics/bond_store.h): partner IDs and history columns. The bonds of an atom travel with
//    it between ranks (pack_exchange) and into restart files (pack_restart), which therefore
//    read back on any number of ranks.
//  - After every neighbour-list rebuild (pre_neighbor) the store drops broken bonds, orders the
//    bonds by their owner's local index and finds each partner among the local and ghost atoms
//    (atom map, closest image). The ghost cutoff covers the longest bond (extend_cut_ghost).
//  - Before the pair forces of every step (pre_force) it computes every bond: kBatchLanes at a
//    time in SIMD lanes (physics/bond_batch.h), the scalar bond_step() for any lane that softens,
//    breaks or turns past the lanes' range. Loads on ghost partners return to their owners by
//    reverse communication. The set-up evaluation of a run has no increments (dt 0).
//  - It records breaks for fix softbond/cracks, sums bond energy for fix softbond/energy, and
//    sums bond stiffnesses for the critical-time-step check of fix softbond/guard.
// Outputs: f_softbond_bonds (global scalar) the store's bytes per bond [B]; local array, one
// row per intact bond at the steps a dump writes (dump local ... f_softbond_bonds[k]):
// kLocalColumns, see doc/fix_softbond_bonds.md.
#ifndef SOFTBOND_FIX_SOFTBOND_BONDS_H
#define SOFTBOND_FIX_SOFTBOND_BONDS_H

#include <cstdint>
#include <functional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "fix.h"
#include "physics/bond_batch.h"
#include "physics/bond_store.h"
#include "softbond_bond_config.h"
#include "softbond_records.h"
#include "softbond_timestep_guard.h"

namespace softbond {

class FixSoftbondBonds : public LAMMPS_NS::Fix {
 public:
  static constexpr const char *kId = "softbond_bonds";
  static constexpr const char *kStyle = "softbond/bonds";
  static constexpr int kLocalColumns = 11;  // columns of the local array
  // The store of lmp, or nullptr.
  static FixSoftbondBonds *find(LAMMPS_NS::LAMMPS *lmp);
  // The store of lmp, created if absent (needs the simulation box).
  static FixSoftbondBonds *ensure(LAMMPS_NS::LAMMPS *lmp);
  // The store of lmp configured by a cohesion softbond model; else the run stops with an
  // error naming the style that needs it (e.g. "fix softbond/cracks").
  static FixSoftbondBonds *require(LAMMPS_NS::LAMMPS *lmp, const char *style);

  FixSoftbondBonds(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg);
  ~FixSoftbondBonds() override;
  int setmask() override;
  void init() override;
  void post_run() override;
  void setup_pre_neighbor() override;
  void pre_neighbor() override;
  void setup_pre_force(int vflag) override;
  void pre_force(int vflag) override;
  double extend_cut_ghost() override;

  int pack_exchange(int i, double *buf) override;
  int unpack_exchange(int nlocal, double *buf) override;
  int pack_restart(int i, double *buf) override;
  void unpack_restart(int nlocal, int nth) override;
  int size_restart(int i) override;
  int maxsize_restart() override;
  void write_restart(FILE *fp) override;
  void restart(char *buf) override;
  int pack_reverse_comm(int n, int first, double *buf) override;
  void unpack_reverse_comm(int n, int *list, double *buf) override;
  double memory_usage() override;
  void setup(int vflag) override;
  void end_of_step() override;
  double compute_scalar() override;
  double compute_vector(int i) override;

  // The cohesion model's constants for this run (called at every init).
  void configure(const BondModelConfig &config);
  bool configured() const { return configured_; }
  const BondModelConfig &config() const { return config_; }

  // Bonds every pair of group atoms whose surface gap is <= gap_factor (R1 + R2)/2 and that
  // is not bonded yet; strengths drawn from seed and the atom IDs. Collective. Returns the
  // number installed on all ranks; min_gap_ratio gets the smallest gap / ((R1 + R2)/2) seen.
  int64_t install(double gap_factor, uint64_t seed, int groupbit, double *min_gap_ratio);
  // Longest gap factor an install of this run will use (ghost cutoff).
  void expect_install(double gap_factor);
  // Removes the intact bonds for which cuts(i, j) is true, i the owner (local), j the partner's
  // image nearest it (local or ghost): a notch (fix softbond/notch). No crack is recorded, and
  // installed() no longer counts them. Collective; returns the number removed on all ranks.
  int64_t cut(const std::function<bool(int i, int j)> &cuts);

  // Census of all ranks (collective): intact bonds, of which softening.
  std::pair<int64_t, int64_t> census();
  int64_t installed() const { return installed_; }

  // Break records (kept while fix softbond/cracks exists).
  std::vector<BreakEvent> take_breaks();
  // The intact bonds of this rank, with their loads now.
  std::vector<BondSegment> segments() const;

  // Elastic energy of the last force evaluation (summed while fix softbond/energy exists).
  bool sum_energy() const { return sum_energy_; }
  double bond_energy_J() const { return bond_energy_J_; }
  double point_energy_J() const { return point_energy_J_; }
  void add_point_energy(double energy_J) { point_energy_J_ += energy_J; }

  glue::TimestepEstimator &timestep_estimator() { return estimator_; }

 private:
  struct Pair {
    int i1, i2;  // local index of the owner, local or ghost index of the partner
  };
  using StepFn = void (FixSoftbondBonds::*)(double dt_s);
  template <int... I>
  static constexpr std::array<StepFn, kVariants> step_table(std::integer_sequence<int, I...>);

  void refresh();
  void index_owners();
  void compute(double dt_s);
  template <int Index>
  void step(double dt_s);
  template <int Index, bool Uniform>
  void gather(int first, int count);
  template <int Index>
  void set_lane_constants(int l, const BondPairParams &q);
  template <int Index>
  void scalar_step(int b, double dt_s);
  PairMotion motion(int b, double dt_s) const;
  void add_loads(int b, const PairLoads &loads);
  double *f_ = nullptr, *torque_ = nullptr;  // the atoms' force and torque arrays this step
  int nlocal_ = 0;
  bool uniform_lanes_ = false;  // one set of lane constants for every bond (config_)
  BondConstants constants_of(int b) const;
  double stretch_m(int b, const BondHistory &h) const;
  int pack_bonds_of(int tag, double *buf, bool mark_sent);
  void record_break(int b, const PairMotion &m, const BondConstants &c, const BondHistory &h,
                    const BondForces &out);
  void return_ghost_sums(int width);
  void sum_energy_now();
  void add_bond_stiffness();
  BondSegment segment(int b) const;
  void fill_local_array();
  void store_contact_history();
  void require_ready(const char *what) const;
  bool try_bond(int i, int j, double gap_factor, uint64_t seed, double *min_gap_ratio);
  double bond_reach_m() const;
  double stretch_per_stress() const;
  int intact_of(int tag) const;

  BondStore store_;
  std::vector<Pair> pairs_;  // per bond, valid from refresh() to the next exchange
  std::unordered_map<int, std::pair<int, int>> by_owner_;  // owner ID -> first bond, count
  BondModelConfig config_;
  bool configured_ = false;
  BondLanes lanes_{};
  std::vector<double> ghost_sums_;  // per ghost atom: loads (6) or stiffnesses (2)
  int comm_width_ = 6;
  bool any_bonds_ = false;        // on any rank, as of the last refresh
  bool pairs_valid_ = false;      // pairs_ matches the store and the atoms
  double bond_reach_m_ = 0.0;     // longest bond before it breaks, all ranks [m]
  double install_reach_m_ = 0.0;  // longest bond an install of this run makes [m]
  int64_t installed_ = 0;
  bool record_breaks_ = false;
  std::vector<BreakEvent> breaks_;
  bool sum_energy_ = false;
  double bond_energy_J_ = 0.0, point_energy_J_ = 0.0;
  glue::TimestepEstimator estimator_;
  std::vector<double> local_rows_;     // storage of array_local
  std::vector<double *> local_index_;  // its row pointers
};

}  // namespace softbond

#endif
