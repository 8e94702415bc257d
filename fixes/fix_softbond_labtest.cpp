#include "fix_softbond_labtest.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <vector>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_args.h"
#include "fix_softbond_cracks.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "region.h"
#include "signal_handling.h"
#include "update.h"
#include "variable.h"
#include "verlet.h"

namespace softbond {
namespace {

constexpr const char *kStyle = "fix softbond/labtest";
constexpr int kRestartDoubles = 14;

// Verlet that runs to the next check of the lab fix, lets it decide, and ends the run at
// its stop (Run then reports the steps actually done).  At a checkpoint it cleans up,
// writes the checkpoint and sets the run up again, as a resumed run starts.
class LabVerlet : public LAMMPS_NS::Verlet {
 public:
  explicit LabVerlet(LAMMPS_NS::LAMMPS *lmp) : Verlet(lmp, 0, nullptr) {}
  void run(int n) override {
    FixSoftbondLabtest *lab = FixSoftbondLabtest::find(lmp);
    if (!lab || lab->stopped()) return Verlet::run(n);
    lab->require_setup();
    int done = 0;
    while (done < n) {
      const int to_check = lab->steps_to_next_check();
      const int k = std::min(n - done, to_check);
      Verlet::run(k);
      done += k;
      if (LAMMPS_NS::SignalHandler::request_quit) break;
      if (k < to_check) continue;
      const FixSoftbondLabtest::Action a = lab->check();
      if (a == FixSoftbondLabtest::Action::kStop) break;
      if (a != FixSoftbondLabtest::Action::kCheckpoint) continue;
      cleanup();
      lab->write_checkpoint();
      lmp->init();
      setup();
    }
    update->nsteps = done;
  }
};

std::string fmt(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  return buf;
}

}  // namespace

FixSoftbondLabtest::FixSoftbondLabtest(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg) {
  vector_flag = 1;
  size_vector = 8;
  global_freq = 1;
  extvector = 0;
  restart_global = 1;
  for (int f = 0; f < modify->nfix; ++f)
    if (modify->fix[f] && modify->fix[f] != this &&
        strcmp(modify->fix[f]->style, "softbond/labtest") == 0)
      error->all(FLERR,
                 "fix softbond/labtest: only one such fix may be defined ('unfix' it first)");
  parse(narg, arg);
  set_hard_stop();
  find_zone();
  if (!dynamic_cast<LabVerlet *>(update->integrate)) {
    LAMMPS_NS::Integrate *plain = update->integrate;
    update->integrate = new LabVerlet(lmp);
    delete plain;
  }
}

FixSoftbondLabtest *FixSoftbondLabtest::find(LAMMPS_NS::LAMMPS *lmp) {
  for (int f = 0; f < lmp->modify->nfix; ++f)
    if (strcmp(lmp->modify->fix[f]->style, "softbond/labtest") == 0)
      return static_cast<FixSoftbondLabtest *>(lmp->modify->fix[f]);
  return nullptr;
}

void FixSoftbondLabtest::parse(int narg, char **arg) {
  for (int a = 3; a < narg;) parse_keyword(arg[a], a, narg, arg);
  for (const std::string *req : {&test_, &stress_var_, &strain_var_, &outdir_})
    if (req->empty())
      error->all(FLERR,
                 "fix softbond/labtest: keywords test, stress, strain and outdir are required");
  if (maxstrain_ <= 0 && !have_bond_)
    error->all(FLERR,
               "fix softbond/labtest: maxstrain 0 (from the material) needs keyword bond "
               "SIGMA CHI TAU EB KAPPAB");
}

// The numeric keywords: accepted range and where the value goes.
struct NumericKeyword {
  const char *key;
  double lo, hi;
  const char *range;
  std::function<void(double)> set;
};

bool FixSoftbondLabtest::parse_number_keyword(const std::string &key, int &a, int narg,
                                              char **arg) {
  constexpr double kBig = 1e300, kBelow1 = 1 - 1e-12;
  const NumericKeyword table[] = {
      {"every", 1, 1e9, "1 <= every <= 1e9", [this](double v) { every_ = int(v); }},
      {"stopfrac", 1e-12, kBelow1, "0 < stopfrac < 1", [this](double v) { rule_.stopfrac = v; }},
      {"rise", 0, kBelow1, "0 <= rise < 1", [this](double v) { rule_.rise = v; }},
      {"margin", 0, kBig, "margin >= 0", [this](double v) { rule_.margin = v; }},
      {"minchecks", 1, 1e9, "1 <= minchecks", [this](double v) { rule_.minchecks = long(v); }},
      {"mincracks", 0, 1e15, "mincracks >= 0", [this](double v) { rule_.mincracks = long(v); }},
      {"maxstrain", 0, kBig, "maxstrain >= 0 (0: from the material)",
       [this](double v) { maxstrain_ = v; }},
      {"strainbase", 0, kBig, "strainbase >= 0", [this](double v) { strainbase_ = v; }},
      {"failmult", 1e-12, kBig, "failmult > 0", [this](double v) { failmult_ = v; }},
      {"maxsteps", 0, 1e15, "maxsteps >= 0 (0: none)",
       [this](double v) { rule_.maxsteps = long(v); }},
      {"lostfrac", 0, kBelow1, "0 <= lostfrac < 1", [this](double v) { lostfrac_ = v; }},
      {"lossmax", 0, 1, "0 <= lossmax <= 1", [this](double v) { lossmax_ = v; }},
      {"progress", 0, kBig, "progress >= 0 s (0: none)", [this](double v) { progress_s_ = v; }},
  };
  for (const NumericKeyword &k : table) {
    if (key != k.key) continue;
    require_values(error, kStyle, a, 1, narg, arg);
    const double v = parse_number(error, kStyle, k.key, arg[a + 1]);
    if (!(v >= k.lo && v <= k.hi)) out_of_range(error, kStyle, k.key, v, k.range);
    k.set(v);
    a += 2;
    return true;
  }
  return false;
}

// Keywords with one word: names, paths and the two variables.
bool FixSoftbondLabtest::parse_word_keyword(const std::string &key, int &a, int narg, char **arg) {
  std::string *const words[] = {&test_,     &outdir_,     &cracks_id_,
                                &json_var_, &stress_var_, &strain_var_};
  const char *names[] = {"test", "outdir", "cracks", "json", "stress", "strain"};
  for (int k = 0; k < 6; ++k) {
    if (key != names[k]) continue;
    require_values(error, kStyle, a, 1, narg, arg);
    const std::string v = arg[a + 1];
    if (k >= 4 && v.rfind("v_", 0) != 0) {
      const std::string msg = std::string(kStyle) + ": " + key + " = '" + v +
                              "' is not accepted; accepted: v_NAME (an equal-style variable)";
      error->all(FLERR, msg.c_str());
    }
    *words[k] = k >= 4 ? v.substr(2) : v;
    a += 2;
    return true;
  }
  return false;
}

void FixSoftbondLabtest::parse_keyword(const std::string &key, int &a, int narg, char **arg) {
  if (parse_number_keyword(key, a, narg, arg) || parse_word_keyword(key, a, narg, arg)) return;
  if (key == "lossok") {
    require_values(error, kStyle, a, 1, narg, arg);
    const std::string v = arg[a + 1];
    if (v != "yes" && v != "no") {
      const std::string msg =
          std::string(kStyle) + ": lossok = '" + v + "' is not accepted; accepted values: yes no";
      error->all(FLERR, msg.c_str());
    }
    lossok_ = v == "yes";
    a += 2;
  } else if (key == "bond") {
    parse_bond(a, narg, arg);
  } else if (key == "zone") {
    parse_zone(a, narg, arg);
  } else if (key == "rows" || key == "checkpoint") {
    require_values(error, kStyle, a, 2, narg, arg);
    if (key == "rows") {
      rows_part_ = arg[a + 1];
      rows_main_ = arg[a + 2];
    } else {
      const double n = parse_number(error, kStyle, "checkpoint", arg[a + 1]);
      if (!(n >= 0)) out_of_range(error, kStyle, "checkpoint", n, ">= 0 steps (0: none)");
      checkpoint_every_ = long(n);
      state_file_ = arg[a + 2];
    }
    a += 3;
  } else {
    const std::string msg = std::string(kStyle) + ": unknown keyword '" + key +
                            "'; accepted keywords: test stress strain outdir every cracks "
                            "stopfrac rise margin minchecks mincracks maxstrain strainbase "
                            "failmult bond maxsteps lostfrac lossmax lossok progress checkpoint "
                            "rows json zone";
    error->all(FLERR, msg.c_str());
  }
}

// zone REGION N (keyword or fix_modify): N cracks of the loading inside REGION before the
// post-peak stop.
void FixSoftbondLabtest::parse_zone(int &a, int narg, char **arg) {
  require_values(error, kStyle, a, 2, narg, arg);
  zone_region_ = arg[a + 1];
  const double n = parse_number(error, kStyle, "zone N", arg[a + 2]);
  if (!(n >= 0 && n <= 1e15)) out_of_range(error, kStyle, "zone N", n, ">= 0 cracks");
  rule_.zonecracks = long(n);
  zone_ = nullptr;
  a += 3;
}

int FixSoftbondLabtest::modify_param(int narg, char **arg) {
  if (narg < 1 || std::strcmp(arg[0], "zone") != 0) return 0;
  int a = 0;
  parse_zone(a, narg, arg);
  find_zone();
  return 3;
}

void FixSoftbondLabtest::parse_bond(int &a, int narg, char **arg) {
  require_values(error, kStyle, a, 5, narg, arg);
  const char *names[5] = {"bond SIGMA", "bond CHI", "bond TAU", "bond EB", "bond KAPPAB"};
  for (int k = 0; k < 5; ++k) bond_[k] = parse_number(error, kStyle, names[k], arg[a + 1 + k]);
  for (int k : {0, 2, 3, 4})
    if (!(bond_[k] > 0)) out_of_range(error, kStyle, names[k], bond_[k], "> 0");
  if (!(bond_[1] >= 0)) out_of_range(error, kStyle, names[1], bond_[1], ">= 0");
  have_bond_ = true;
  a += 6;
}

void FixSoftbondLabtest::set_hard_stop() {
  rule_.maxstrain = maxstrain_;
  if (maxstrain_ > 0) return;
  const LabHardStop h =
      lab_hard_stop(strainbase_, failmult_, bond_[0], bond_[1], bond_[2], bond_[3], bond_[4]);
  rule_.maxstrain = h.strain;
  maxstrain_source_ = h.source;
}

int FixSoftbondLabtest::find_variable(const std::string &name, const char *keyword) const {
  const int i = input->variable->find(const_cast<char *>(name.c_str()));
  if (i < 0 || !input->variable->equalstyle(i)) {
    const std::string msg = std::string(kStyle) + ": " + keyword + " = 'v_" + name +
                            "' is not an equal-style variable; accepted: v_NAME of a defined "
                            "equal-style variable";
    error->all(FLERR, msg.c_str());
  }
  return i;
}

void FixSoftbondLabtest::init() {
  istress_ = find_variable(stress_var_, "stress");
  istrain_ = find_variable(strain_var_, "strain");
  cracks_ = dynamic_cast<FixSoftbondCracks *>(modify->find_fix_id(cracks_id_.c_str()));
  if (!cracks_) {
    const std::string msg = std::string(kStyle) + ": cracks = '" + cracks_id_ +
                            "' is not the ID of a fix softbond/cracks; define that fix first";
    error->all(FLERR, msg.c_str());
  }
  find_zone();
  if (!dynamic_cast<LabVerlet *>(update->integrate))
    error->all(FLERR,
               "fix softbond/labtest: run_style was changed after the fix was defined; define "
               "the fix after run_style");
}

void FixSoftbondLabtest::require_setup() const {
  if (set_up_) return;
  error->all(FLERR,
             "fix softbond/labtest: the run after defining the fix skipped the set-up "
             "(run N pre no): the fixes defined since the last run were never set up; use "
             "run N (pre yes)");
}

void FixSoftbondLabtest::find_zone() {
  if (zone_region_.empty()) return;
  const int i = domain->find_region(const_cast<char *>(zone_region_.c_str()));
  if (i < 0) {
    const std::string msg = std::string(kStyle) + ": zone = '" + zone_region_ +
                            "' is not the ID of a region; accepted: the ID of a defined region";
    error->all(FLERR, msg.c_str());
  }
  zone_ = domain->regions[i];
}

double FixSoftbondLabtest::count(int k) const { return cracks_->compute_vector(k); }

long FixSoftbondLabtest::zone_count() const {
  if (!zone_) return 0;
  return cracks_->loading_cracks_where(
      [this](const double *x) { return zone_->match(x[0], x[1], x[2]) != 0; });
}

LabCheck FixSoftbondLabtest::measure() {
  LabCheck c;
  modify->clearstep_compute();
  c.stress = input->variable->compute_equal(istress_);
  c.strain = input->variable->compute_equal(istrain_);
  modify->addstep_compute(update->ntimestep + every_);
  c.step = long(update->ntimestep);
  n_tensile_ = long(count(2));
  n_shear_ = long(count(3));
  c.cracks = n_tensile_ + n_shear_ - cracks0_;
  c.zone_cracks = zone_count();
  c.atoms = long(atom->natoms);
  return c;
}

void FixSoftbondLabtest::setup(int) {
  if (comm->me == 0) {
    std::filesystem::create_directories(outdir_ + "/frames");
    clock_ = MPI_Wtime();
    if (!set_up_) wall0_ = clock_, next_progress_ = clock_ + progress_s_;  // elapsed from here
  }
  set_up_ = true;
  clock_step_ = long(update->ntimestep);
  if (started_) return cracks_->start_loading();
  const LabCheck c = measure();
  state_.start_step = c.step;
  state_.start_stress = c.stress;
  state_.start_strain = c.strain;
  last_checkpoint_ = c.step;
  natoms0_ = c.atoms;
  rule_.minatoms = natoms0_ - long(std::floor(lostfrac_ * double(natoms0_)));
  cracks0_ = long(count(4));
  count_bonds();
  cracks_->start_loading();
  started_ = true;
  check_bond_loss();
}

// Collective: the bonds installed and those broken so far (before loading, once loading started
// these are kept).
void FixSoftbondLabtest::count_bonds() {
  if (!cracks_) init();
  installed_ = long(count(5));
  lost_before_ = installed_ - long(count(0));
}

void FixSoftbondLabtest::check_bond_loss() {
  const double share = lab_loss_share(installed_, installed_ - lost_before_);
  if (share <= lossmax_ || lossok_) return;
  char msg[900];
  std::snprintf(
      msg, sizeof msg,
      "fix softbond/labtest (test %s): %ld of %ld bonds (%.1f %%) broke before loading "
      "(bond installation, free relaxation, consolidation); accepted lossmax %g (%.0f "
      "%%, -var lossmax): the bonds are too weak for the locked-in stress of the packing (raise "
      "sigma or tau, lower chi or the gap); -var lossok 1 loads the specimen anyway",
      test_.c_str(), lost_before_, installed_, 100 * share, lossmax_, 100 * lossmax_);
  error->all(FLERR, msg);
}

int FixSoftbondLabtest::steps_to_next_check() const {
  const long since = long(update->ntimestep) - state_.start_step;
  return int(every_ - ((since % every_) + every_) % every_);
}

// A loading strain that changed by less than kStillStrain in the first check interval is no
// loading: a lab test moves its boundary by about rate x dt x every, 1e-5 and more.
void FixSoftbondLabtest::check_loading_moved(const LabCheck &c) const {
  constexpr double kStillStrain = 1e-12;  // [-]
  if (std::fabs(c.strain - state_.start_strain) >= kStillStrain) return;
  char msg[700];
  std::snprintf(msg, sizeof msg,
                "fix softbond/labtest (test %s): the loading did not move the platens or grips: "
                "strain v_%s changed by %g (< %g) in the first check interval (%d steps from "
                "step %ld); accepted: a strain that grows (a loading speed > 0, -var rate)",
                test_.c_str(), strain_var_.c_str(), c.strain - state_.start_strain, kStillStrain,
                every_, state_.start_step);
  error->all(FLERR, msg);
}

FixSoftbondLabtest::Action FixSoftbondLabtest::check() {
  const LabCheck c = measure();
  if (state_.checks == 0) check_loading_moved(c);
  if (lab_update_peak(state_, c)) write_particles("peak_particles.vtk");
  reason_ = lab_decide(rule_, state_, c);
  if (reason_ != LabStop::kNone) {
    finish(c);
    return Action::kStop;
  }
  progress(c);
  if (checkpoint_every_ > 0 && c.step - last_checkpoint_ >= checkpoint_every_)
    return Action::kCheckpoint;
  return Action::kContinue;
}

void FixSoftbondLabtest::progress(const LabCheck &c) {
  if (comm->me != 0 || progress_s_ <= 0) return;
  const double now = MPI_Wtime();
  if (now < next_progress_) return;
  const double sps = double(c.step - clock_step_) / std::max(now - clock_, 1e-9);
  const double per_step =
      (c.strain - state_.start_strain) / double(std::max(1L, c.step - state_.start_step));
  const double eta = lab_eta_s(rule_.maxstrain - (c.strain - state_.start_strain), per_step, sps);
  const std::string line =
      lab_progress_line(test_.c_str(), c.step, c.strain, rule_.maxstrain, c.stress, state_.peak,
                        rule_.stopfrac, n_tensile_, n_shear_, sps, now - wall0_, eta);
  std::fputs(line.c_str(), stderr);
  std::fflush(stderr);
  clock_ = now;
  clock_step_ = c.step;
  next_progress_ = now + progress_s_;
}

void FixSoftbondLabtest::write_particles(const std::string &name) const {
  const std::string cmd =
      "write_dump all custom/vtk " + outdir_ + "/frames/" + name + " id type radius x y z vx vy vz";
  input->one(cmd.c_str());
}

void FixSoftbondLabtest::finish(const LabCheck &c) {
  write_particles("stop_particles.vtk");
  cracks_->write_frame(outdir_ + "/frames/peak_cracks.vtp", state_.peak_step);
  cracks_->write_frame(outdir_ + "/frames/stop_cracks.vtp", c.step);
  cracks_->close_series();
  const std::string set = std::string("variable lab_reason string ") + lab_stop_name(reason_);
  input->one(set.c_str());
  write_stop_json(c);
  append_rows();
  if (reason_ != LabStop::kPostPeak) print_no_strength(c);
}

std::string FixSoftbondLabtest::member_text() const {
  if (json_var_.empty()) return "";
  const char *text = input->variable->retrieve(const_cast<char *>(json_var_.c_str()));
  if (!text) {
    const std::string msg = std::string(kStyle) + ": json = '" + json_var_ +
                            "' is not a defined variable; accepted: the name of a string "
                            "variable holding ,\"member\": value ...";
    error->all(FLERR, msg.c_str());
  }
  return text;
}

// stop.json's "zone" member: the zone region, the cracks it asks for and those in it at the stop.
std::string FixSoftbondLabtest::zone_json(const LabCheck &c) const {
  if (zone_region_.empty()) return "";
  return ", \"zone\": {\"region\": \"" + zone_region_ +
         "\", \"cracks_required\": " + std::to_string(rule_.zonecracks) +
         ", \"cracks\": " + std::to_string(c.zone_cracks) + "}";
}

void FixSoftbondLabtest::write_stop_json(const LabCheck &c) const {
  const std::string extra = member_text();
  if (comm->me != 0) return;
  const bool reached = reason_ == LabStop::kPostPeak;
  const std::string q = "\"", why = q + lab_stop_name(reason_) + q;
  std::ostringstream j;
  j << "{\"test\": " << q << test_ << q << ", \"reason\": " << why << ", \"stop_reason\": " << why
    << ", \"reached_peak\": " << (reached ? "true" : "false") << ", \"final_step\": " << c.step
    << ", \"loading_steps\": " << c.step - state_.start_step
    << ", \"peak_stress_pa\": " << (reached ? fmt(state_.peak) : "null")
    << ", \"max_stress_pa\": " << fmt(state_.peak)
    << ", \"peak_strain\": " << fmt(state_.peak_strain) << ", \"peak_step\": " << state_.peak_step
    << ", \"stress_pa\": " << fmt(c.stress) << ", \"strain\": " << fmt(c.strain)
    << ", \"max_strain\": " << fmt(rule_.maxstrain) << ", \"max_strain_source\": " << q
    << maxstrain_source_ << q << ", \"n_tensile\": " << n_tensile_ << ", \"n_shear\": " << n_shear_
    << ", \"n_lost\": " << natoms0_ - c.atoms << ", \"frames\": {\"peak\": " << state_.peak_step
    << ", \"peak_particles\": " << state_.peak_step
    << ", \"post80\": " << (reached ? std::to_string(c.step) : "null") << ", \"stop\": " << c.step
    << "}, \"n_bonds_installed\": " << installed_
    << ", \"n_bonds_broken_before_loading\": " << lost_before_
    << ", \"bond_loss_share\": " << fmt(lab_loss_share(installed_, installed_ - lost_before_))
    << zone_json(c) << extra << "}\n";
  std::ofstream(outdir_ + "/stop.json") << j.str();
}

void FixSoftbondLabtest::print_no_strength(const LabCheck &c) const {
  if (comm->me != 0) return;
  std::fprintf(stderr,
               "in.%s: stopped by %s at step %ld, strain %.4g (max strain %.4g), before the "
               "stress fell below %g x its maximum (%.4g MPa): no strength (stop.json "
               "reached_peak false)\n",
               test_.c_str(), lab_stop_name(reason_), c.step, c.strain, rule_.maxstrain,
               rule_.stopfrac, state_.peak / 1e6);
  std::fflush(stderr);
}

// The rows of the part table (after its header line) appended to the main table; the part
// table removed.
void FixSoftbondLabtest::append_rows() const {
  if (comm->me != 0 || rows_part_.empty() || !std::filesystem::exists(rows_part_)) return;
  {
    std::ifstream part(rows_part_);
    std::ofstream main(rows_main_, std::ios::app);
    std::string line;
    std::getline(part, line);
    while (std::getline(part, line)) main << line << "\n";
  }
  std::filesystem::remove(rows_part_);
}

// restart/lab.restart and restart/state.in (the scene's state file and the step), each
// written to a temporary name and renamed, the state last.
void FixSoftbondLabtest::write_checkpoint() {
  last_checkpoint_ = long(update->ntimestep);
  const std::string dir = outdir_ + "/restart/";
  if (comm->me == 0) std::filesystem::create_directories(dir);
  input->one(("write_restart " + dir + "lab.restart.new").c_str());
  if (comm->me != 0) return;
  std::filesystem::rename(dir + "lab.restart.new", dir + "lab.restart");
  {
    std::ofstream out(dir + "state.new");
    if (!state_file_.empty()) out << std::ifstream(state_file_).rdbuf();
    out << "variable rs_step index " << update->ntimestep << "\n";
  }
  std::filesystem::rename(dir + "state.new", dir + "state.in");
}

double FixSoftbondLabtest::compute_vector(int k) {
  if (k >= 5 && !started_) count_bonds();
  switch (k) {
    case 0:
      return state_.peak;
    case 1:
      return state_.peak_strain;
    case 2:
      return double(state_.peak_step);
    case 3:
      return double(int(reason_));
    case 4:
      return rule_.maxstrain;
    case 5:
      return double(lost_before_);
    case 6:
      return lab_loss_share(installed_, installed_ - lost_before_);
    default:
      return double(installed_);
  }
}

// Restart record: the start of loading, the running peak and the counts before loading.
void FixSoftbondLabtest::write_restart(FILE *fp) {
  if (comm->me != 0) return;
  const double list[kRestartDoubles] = {double(state_.start_step),
                                        state_.start_stress,
                                        state_.start_strain,
                                        double(state_.checks),
                                        state_.peak,
                                        state_.peak_strain,
                                        double(state_.peak_step),
                                        double(state_.peak_check),
                                        double(natoms0_),
                                        double(cracks0_),
                                        double(installed_),
                                        double(lost_before_),
                                        double(last_checkpoint_),
                                        double(rule_.minatoms)};
  const int size = int(sizeof(list));
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list, sizeof(double), kRestartDoubles, fp);
}

void FixSoftbondLabtest::restart(char *buf) {
  const double *v = reinterpret_cast<const double *>(buf);
  state_.start_step = long(v[0]);
  state_.start_stress = v[1];
  state_.start_strain = v[2];
  state_.checks = long(v[3]);
  state_.peak = v[4];
  state_.peak_strain = v[5];
  state_.peak_step = long(v[6]);
  state_.peak_check = long(v[7]);
  natoms0_ = long(v[8]);
  cracks0_ = long(v[9]);
  installed_ = long(v[10]);
  lost_before_ = long(v[11]);
  last_checkpoint_ = long(v[12]);
  rule_.minatoms = long(v[13]);
  started_ = true;
}

}  // namespace softbond
