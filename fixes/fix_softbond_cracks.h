// fix ID all softbond/cracks [file F.csv] [append yes|no] [vtk PREFIX N]
//                            [bonds PREFIX N]
//
// Records every softbond break exactly once as a micro-crack (mode 1 =
// tensile by Ma & Huang Eq. 1, 2 = shear by Eq. 2), also with newton off,
// pairs straddling ranks and across restarts.  Documentation:
// doc/fix_softbond_cracks.md.
//   file F      CSV table of cracks (one row per crack, header with units)
//   append yes  append to an existing table (after read_restart the table is
//               rewritten from the restart data whatever append says)
//   vtk P N     every N steps write P_<step>.vtp (all cracks so far, as
//               points with arrays mode, normal, radius, step, ...) and P.pvd
//   bonds P N   every N steps write P_<step>.vtp with the intact bonds as
//               lines (cell arrays softened, damage) and P.pvd
// Events are taken from the bond store (fixes/fix_softbond_bonds.h) only at output steps (thermo,
// VTK), when a value is read, at restart writes and at the end of a run.  The restart data hold
// every crack so far.  One softbond/cracks fix per simulation.
// Global vector (thermo: f_ID[k]): 1 intact bonds, 2 bonds in softening,
// 3 tensile cracks, 4 shear cracks, 5 all cracks, 6 bonds installed,
// 7 tensile cracks that met Eq. 2 in the same step (ties, recorded as tensile).
// CSV column bending_share = Rbar|theta| / (|delta_n| + Rbar|theta|) [-].
#ifndef SOFTBOND_FIX_SOFTBOND_CRACKS_H
#define SOFTBOND_FIX_SOFTBOND_CRACKS_H

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "fix.h"
#include "softbond_records.h"

namespace softbond {

class PvdSeries;
class FixSoftbondBonds;

class FixSoftbondCracks : public LAMMPS_NS::Fix {
 public:
  FixSoftbondCracks(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg);
  ~FixSoftbondCracks() override;
  int setmask() override;
  void init() override;
  void setup(int vflag) override;
  void end_of_step() override;
  void post_run() override;
  double compute_vector(int n) override;
  void write_restart(FILE *fp) override;
  void restart(char *buf) override;
  // Collective: every crack with step <= last_step as one VTK frame (path, rank 0 writes).
  void write_frame(const std::string &path, LAMMPS_NS::bigint last_step);
  // Collective: a frame of the periodic series (P_<step>.vtp, P.pvd) at the current step,
  // unless the series already ends there or has no prefix; closes a series with a stop state.
  void close_series();
  // Collective: the cracks of the loading (phase 1) whose contact point x_c [m] `inside`
  // accepts; rank 0 counts, every rank returns the count.
  long loading_cracks_where(const std::function<bool(const double *)> &inside);
  // Collective: the cracks recorded from now on are of the loading (CSV column phase 1).
  void start_loading();
  // fix_modify ID vtk PREFIX N: the crack VTK series, once (e.g. after a relaxation).
  int modify_param(int narg, char **arg) override;

 private:
  void parse(int narg, char **arg);
  void open_outputs();
  void collect();
  void rewrite_csv();
  void write_csv(const std::vector<BreakEvent> &events);
  void write_crack_vtk();
  void write_crack_polydata(const std::string &path, LAMMPS_NS::bigint last_step) const;
  void write_bond_vtk();
  bool output_step(int every) const;

  FixSoftbondBonds *store_ = nullptr;  // the bond store, found at init
  std::string csv_path_;
  bool append_ = false;
  FILE *csv_ = nullptr;
  std::string vtk_prefix_, bond_prefix_;
  int vtk_every_ = 0, bond_every_ = 0;
  std::vector<BreakEvent> all_;  // rank 0: every crack so far (VTK, restart)
  double n_tensile_ = 0, n_shear_ = 0;
  double bonds_intact_ = 0, bonds_softening_ = 0;  // census at the last collect
  int phase_ = kPhaseBeforeLoading;                // CrackPhase of the cracks collected from now on
  double n_ties_ = 0;  // tensile cracks that also met Eq. 2 in the same step
  // LIGGGHTS does not restore the simulation time from a restart file; the
  // fix stores (step, time) and adds the difference to every later crack.
  double restart_step_ = -1, restart_time_s_ = 0, time_offset_s_ = 0;
  double sim_time_s() const;
  PvdSeries *crack_series_ = nullptr;
  LAMMPS_NS::bigint last_series_step_ = -1;  // step of the last periodic crack frame
  PvdSeries *bond_series_ = nullptr;
};

}  // namespace softbond

#endif
