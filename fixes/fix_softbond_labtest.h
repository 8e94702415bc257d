// fix ID all softbond/labtest test NAME stress v_S strain v_E outdir DIR [keyword value ...]
//
// Drives a lab test to its end within one `run N`: checks the stress and strain every
// `every` steps, keeps the peak, writes the peak and stop frames, stop.json, progress lines
// on stderr and checkpoints, and ends the run at the stop (stop.json "reason").  The rules
// are in contact_models/physics/lab_test_rule.h; documentation: doc/fix_softbond_labtest.md.
// Global vector (f_ID[k]): 1 peak stress [Pa], 2 peak strain [-], 3 peak step, 4 stop
// reason (0 none, 1 post_peak, 2 max_strain, 3 step_budget, 4 lost_atoms), 5 hard-stop
// strain [-], 6 bonds broken before loading, 7 their share of the installed bonds [-],
// 8 bonds installed (6-8: so far until the loading starts).
#ifndef SOFTBOND_FIX_SOFTBOND_LABTEST_H
#define SOFTBOND_FIX_SOFTBOND_LABTEST_H

#include <string>

#include "fix.h"
#include "physics/lab_test_rule.h"

namespace LAMMPS_NS {
class Region;
}

namespace softbond {

class FixSoftbondCracks;

class FixSoftbondLabtest : public LAMMPS_NS::Fix {
 public:
  FixSoftbondLabtest(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg);
  int setmask() override { return 0; }
  void init() override;
  void setup(int vflag) override;
  double compute_vector(int n) override;
  void write_restart(FILE *fp) override;
  void restart(char *buf) override;
  // fix_modify ID zone REGION N: the post-peak stop asks for N cracks of the loading in REGION.
  int modify_param(int narg, char **arg) override;

  // The lab fix of the simulation, or nullptr.
  static FixSoftbondLabtest *find(LAMMPS_NS::LAMMPS *lmp);
  // Stops unless the fix was set up by a run since it was defined.
  void require_setup() const;
  bool stopped() const { return reason_ != LabStop::kNone; }
  // Steps from now to the next check (>= 1).
  int steps_to_next_check() const;
  enum class Action { kContinue, kCheckpoint, kStop };
  // At a check step: the checks of the stop rule, frames and progress.
  Action check();
  // Between steps, after Verlet::cleanup: restart file and state file.
  void write_checkpoint();

 private:
  void parse(int narg, char **arg);
  void parse_keyword(const std::string &key, int &a, int narg, char **arg);
  bool parse_number_keyword(const std::string &key, int &a, int narg, char **arg);
  bool parse_word_keyword(const std::string &key, int &a, int narg, char **arg);
  void parse_bond(int &a, int narg, char **arg);
  void parse_zone(int &a, int narg, char **arg);
  void set_hard_stop();
  int find_variable(const std::string &name, const char *keyword) const;
  LabCheck measure();
  void check_loading_moved(const LabCheck &c) const;
  void check_bond_loss();
  void count_bonds();
  void progress(const LabCheck &c);
  void finish(const LabCheck &c);
  void write_particles(const std::string &name) const;
  void write_stop_json(const LabCheck &c) const;
  void print_no_strength(const LabCheck &c) const;
  void append_rows() const;
  std::string member_text() const;
  std::string zone_json(const LabCheck &c) const;
  double count(int k) const;  // f_cracks[k + 1]
  long zone_count() const;    // cracks of the loading inside the zone region
  void find_zone();

  std::string test_, stress_var_, strain_var_, outdir_, cracks_id_ = "cracks", json_var_;
  std::string state_file_, rows_part_, rows_main_, zone_region_;
  int every_ = 200, istress_ = -1, istrain_ = -1;
  LabStopRule rule_;
  double maxstrain_ = 0.0, strainbase_ = 0.0, failmult_ = 3.0, lostfrac_ = 0.002;
  double bond_[5] = {0, 0, 0, 0, 0};  // sigma [Pa], chi [-], tau [Pa], Eb [Pa], kappab [-]
  bool have_bond_ = false;
  const char *maxstrain_source_ = "var";
  double lossmax_ = 0.05;
  bool lossok_ = false;
  double progress_s_ = 5.0;
  long checkpoint_every_ = 0;
  FixSoftbondCracks *cracks_ = nullptr;
  LAMMPS_NS::Region *zone_ = nullptr;  // zone REGION N: the region, found at init
  bool set_up_ = false, started_ = false;
  LabState state_;
  long n_tensile_ = 0, n_shear_ = 0;  // crack counts at the last check
  long natoms0_ = 0, cracks0_ = 0, installed_ = 0, lost_before_ = 0;
  long last_checkpoint_ = 0;
  LabStop reason_ = LabStop::kNone;
  double wall0_ = 0.0, clock_ = 0.0, next_progress_ = 0.0;
  long clock_step_ = 0;
};

}  // namespace softbond

#endif
