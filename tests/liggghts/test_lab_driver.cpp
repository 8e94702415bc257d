// What a user of the lab scenes and examples/berea/run-quick sees when a run
// goes wrong or is configured by presets and material snippets, all with the
// documented `-log none -screen /dev/null`:
//  * a missing required -var, an unknown preset or a missing material file
//    stops with a non-zero exit code and a message on stderr naming it (and
//    in OUTDIR/log.lammps once the log is open);
//  * a test stopped by its step budget reports no strength (stop.json
//    reached_peak false, peak_stress_pa null) and says so on stderr, while
//    the progress lines reach stderr;
//  * presets and material snippets set the recorded parameters, and an
//    explicit -var wins over both;
//  * run-quick refuses an unknown PRESET and a missing MATERIAL;
//  * fix softbond/labtest (examples/lab/labtest.in) stops a weak rock (UCS < 1 MPa) post-peak,
//    refuses a specimen that lost more than lossmax of its bonds before loading unless
//    -var lossok 1, stops a loading that does not move, and a first run after it with
//    `pre no`.
// Runs are a few hundred steps of the committed tiny cylinder of the lab tests.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "scene_runner.h"

using softbond_test::json_number;
using softbond_test::read_text;

namespace fs = std::filesystem;

namespace {

const std::string kRepo = SOFTBOND_REPO_DIR;
const std::string kLab = kRepo + "/examples/lab";

struct LabRun {
  int exit_code = -1;
  std::string dir, out, err;
};

std::string fresh_dir(const std::string &name) {
  const fs::path d = fs::path(SOFTBOND_TEST_WORK_DIR) / ("LabDriver." + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

// In dir: liggghts-softbond -in INPUT ARGS -log none -screen /dev/null
LabRun run_input(const std::string &dir, const std::string &input, const std::string &args) {
  LabRun r;
  r.dir = dir;
  const std::string cmd = "cd '" + r.dir + "' && " + softbond_test::softbond_executable() +
                          " -in " + input + " " + args +
                          " -log none -screen /dev/null > stdout.txt 2> stderr.txt";
  const int st = std::system(cmd.c_str());
  r.exit_code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.out = read_text(r.dir + "/stdout.txt");
  r.err = read_text(r.dir + "/stderr.txt");
  return r;
}

// liggghts-softbond -in examples/lab/in.<scene> ARGS -log none -screen /dev/null
LabRun scene(const std::string &name, const std::string &test, const std::string &args) {
  return run_input(fresh_dir(name), kLab + "/in." + test, args);
}

// The committed tiny cylinder of the lab tests (no genesis needed).
std::string tiny_sample() { return kRepo + "/tests/liggghts/data/lab-tiny-cylinder"; }

std::string base_args(const std::string &outdir) {
  return "-var labdir " + kLab + " -var sampledir " + tiny_sample() + " -var outdir " + outdir +
         " -var D0 0.012";
}

// A deck of the tiny cylinder with material.in, a stress and a strain variable, and then the
// given lines (a lab fix and its run), run as `scene` runs.
LabRun lab_fix_deck(const std::string &name, const std::string &lines) {
  const std::string dir = fresh_dir(name);
  std::ofstream(dir + "/" + name + ".in")
      << "variable maxbase equal 0.03\nshell mkdir out\ninclude " << kLab << "/material.in\n"
      << "variable sa equal 0\nvariable ea equal 1e-6*step\n"
      << lines;
  return run_input(dir, name + ".in", base_args("out"));
}

bool has(const std::string &text, const std::string &part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

// The reported case: no -var labdir.  LIGGGHTS 3.8 names no variable in
// "Substitution for illegal variable"; the scene's lab-check line does.
TEST(LabDriver, MissingLabdirIsNamedOnStderrAndInTheLog) {
  const LabRun r = scene("nolabdir", "ucs", "-var sampledir . -var outdir out");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(has(r.err, "ERROR")) << r.err;
  EXPECT_TRUE(has(r.err, "-var labdir DIR")) << r.err;
  EXPECT_TRUE(has(read_text(r.dir + "/out/log.lammps"), "Substitution for illegal variable"));
}

TEST(LabDriver, MissingOutdirAndSampledirAreNamedOnStderr) {
  for (const char *test : {"ucs", "uts", "triaxial", "extension", "brazilian"}) {
    const LabRun a = scene(std::string("nooutdir-") + test, test, "-var labdir " + kLab);
    EXPECT_NE(a.exit_code, 0) << test;
    EXPECT_TRUE(has(a.err, "-var outdir DIR")) << test << ": " << a.err;
    const LabRun b =
        scene(std::string("nosampledir-") + test, test, "-var labdir " + kLab + " -var outdir out");
    EXPECT_NE(b.exit_code, 0) << test;
    EXPECT_TRUE(has(b.err, "-var sampledir DIR")) << test << ": " << b.err;
  }
}

// Scene values are checked by softbond/varcheck (examples/lab/material.in)
// before the sample is read: the message names the -var, the value and the
// accepted range, and nothing has run (no "lab: sample" line in the log).
namespace {

void expect_stopped_before_read(const LabRun &r, const std::string &part) {
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(has(r.err, "ERROR: lab-check: " + part)) << r.err;
  EXPECT_FALSE(has(read_text(r.dir + "/out/log.lammps"), "lab: sample")) << r.dir;
}

}  // namespace

TEST(LabDriver, UnknownPresetStopsWithTheAcceptedOnes) {
  expect_stopped_before_read(
      scene("badpreset", "uts", base_args("out") + " -var preset turbo"),
      "-var preset = turbo is out of range; accepted values: fast standard publication");
}

TEST(LabDriver, NonNumericMaterialValueStopsNamingTheValue) {
  expect_stopped_before_read(scene("nanchi", "ucs", base_args("out") + " -var chi nan"),
                             "-var chi = nan is out of range; accepted range [0,inf)");
}

TEST(LabDriver, LostFractionOutsideItsRangeStopsNamingIt) {
  expect_stopped_before_read(scene("badlost", "ucs", base_args("out") + " -var lostfrac 1.5"),
                             "-var lostfrac = 1.5 is out of range; accepted range [0,1)");
}

TEST(LabDriver, UnknownFrictionSpringStopsWithTheAcceptedOnes) {
  expect_stopped_before_read(
      scene("badfriction", "ucs", base_args("out") + " -var friction histry"),
      "-var friction = histry is out of range; accepted values: history history/objective");
}

// Each value just outside the range the lab scenes document for it.
TEST(LabDriver, EveryOutOfRangeSceneValueStopsNamingTheVarValueAndRange) {
  struct Case {
    const char *test, *var, *value, *message;
  };
  const Case cases[] = {
      {"ucs", "rate", "0", "-var rate = 0 is out of range; accepted range (0,inf) 1/s"},
      {"ucs", "rate", "-1", "-var rate = -1 is out of range; accepted range (0,inf) 1/s"},
      {"ucs", "dtfac", "0", "-var dtfac = 0 is out of range; accepted range (0,inf)"},
      {"ucs", "dtsafety", "2.5", "-var dtsafety = 2.5 is out of range; accepted range (0,2]"},
      {"ucs", "alpha", "1", "-var alpha = 1 is out of range; accepted range [0,1)"},
      {"ucs", "dt", "-1e-8", "-var dt = -1e-8 is out of range; accepted range [0,inf) s"},
      {"ucs", "Ec", "0", "-var Ec = 0 is out of range; accepted range (0,inf) Pa"},
      {"ucs", "Eb", "-2e10", "-var Eb = -2e10 is out of range; accepted range (0,inf) Pa"},
      {"ucs", "kappa", "0", "-var kappa = 0 is out of range; accepted range (0,inf)"},
      {"ucs", "kappab", "0", "-var kappab = 0 is out of range; accepted range (0,inf)"},
      {"ucs", "mu", "-0.1", "-var mu = -0.1 is out of range; accepted range [0,inf)"},
      {"ucs", "sigma", "0", "-var sigma = 0 is out of range; accepted range (0,inf) Pa"},
      {"ucs", "sigsd", "-1", "-var sigsd = -1 is out of range; accepted range [0,inf) Pa"},
      {"ucs", "tau", "0", "-var tau = 0 is out of range; accepted range (0,inf) Pa"},
      {"ucs", "tausd", "-1", "-var tausd = -1 is out of range; accepted range [0,inf) Pa"},
      {"ucs", "chi", "-1", "-var chi = -1 is out of range; accepted range [0,inf)"},
      {"ucs", "mcf", "1.5", "-var mcf = 1.5 is out of range; accepted range [0,1]"},
      {"ucs", "rmul", "0", "-var rmul = 0 is out of range; accepted range (0,inf)"},
      {"ucs", "rho", "0", "-var rho = 0 is out of range; accepted range (0,inf) kg/m^3"},
      {"ucs", "gap", "1.5", "-var gap = 1.5 is out of range; accepted range [0,1]"},
      {"ucs", "seed", "1.5",
       "-var seed = 1.5 is out of range; accepted range whole numbers in [0,inf)"},
      {"ucs", "moments", "of", "-var moments = of is out of range; accepted values: on off"},
      {"ucs", "shearfail", "yes", "-var shearfail = yes is out of range; accepted values: on off"},
      {"ucs", "softening", "1", "-var softening = 1 is out of range; accepted values: on off"},
      {"ucs", "rotation", "exakt",
       "-var rotation = exakt is out of range; accepted values: exact project"},
      {"ucs", "every", "0",
       "-var every = 0 is out of range; accepted range whole numbers in [1,inf)"},
      {"ucs", "vtkevery", "-5",
       "-var vtkevery = -5 is out of range; accepted range whole numbers in [0,inf)"},
      {"ucs", "vtkstrain", "0", "-var vtkstrain = 0 is out of range; accepted range (0,inf)"},
      {"ucs", "stopfrac", "1", "-var stopfrac = 1 is out of range; accepted range (0,1)"},
      {"ucs", "stopfrac", "0", "-var stopfrac = 0 is out of range; accepted range (0,1)"},
      {"ucs", "nrelax", "-1",
       "-var nrelax = -1 is out of range; accepted range whole numbers in [0,inf)"},
      {"ucs", "maxstrain", "-0.01",
       "-var maxstrain = -0.01 is out of range; accepted range [0,inf)"},
      {"ucs", "resume", "2", "-var resume = 2 is out of range; accepted values: 0 1"},
      {"ucs", "D0", "0", "-var D0 = 0 is out of range; accepted range (0,inf) m"},
      {"uts", "tg", "-0.001", "-var tg = -0.001 is out of range; accepted range [0,inf) m"},
      {"triaxial", "confining", "-1e6",
       "-var confining = -1e6 is out of range; accepted range [0,inf) Pa"},
      {"extension", "confining", "-1e6",
       "-var confining = -1e6 is out of range; accepted range [0,inf) Pa"},
      {"triaxial", "nramp", "-1",
       "-var nramp = -1 is out of range; accepted range whole numbers in [0,inf)"},
      {"scb", "tipgrow", "0.6", "-var tipgrow = 0.6 is out of range; accepted range (0,0.5]"},
      {"beam", "tipcracks", "-1",
       "-var tipcracks = -1 is out of range; accepted range whole numbers in [0,inf)"},
      {"triaxial", "memevery", "0",
       "-var memevery = 0 is out of range; accepted range whole numbers in [1,inf)"},
  };
  int n = 0;
  for (const Case &c : cases) {
    const std::string name = std::string("range-") + c.var + "-" + std::to_string(n++);
    SCOPED_TRACE(name);
    // base_args sets D0 itself, so the bad D0 replaces it.
    const std::string args = std::string(c.var) == "D0"
                                 ? "-var labdir " + kLab + " -var sampledir " + tiny_sample() +
                                       " -var outdir out -var D0 0"
                                 : base_args("out") + " -var " + c.var + " " + c.value;
    expect_stopped_before_read(scene(name, c.test, args), c.message);
  }
}

// A misspelt -var stops before anything runs, with the closest name first.
TEST(LabDriver, MisspeltVarStopsBeforeAnyWorkNamingItAndTheClosestNameFirst) {
  const LabRun r = scene("raet", "ucs", base_args("out") + " -var raet 1");
  expect_stopped_before_read(
      r,
      "-var raet is not a variable of in.ucs or of the files it includes (softbond/varcheck); "
      "accepted names, closest first: rate ");
  for (const char *accepted : {" stopfrac ", " confining", " labdir ", " sampledir "})
    EXPECT_EQ(has(r.err, accepted), std::string(accepted) != " confining") << accepted << r.err;
}

// Names a material snippet declares are names of the scene; the run gets
// past the check and stops only at the missing sample.
TEST(LabDriver, VarDeclaredInTheMaterialSnippetIsAccepted) {
  const std::string dir = fresh_dir("snippetvar");
  std::ofstream(dir + "/snippet.in") << "variable extranote index none\n";
  const LabRun r = scene("snippetvar-run", "ucs",
                         "-var labdir " + kLab + " -var sampledir no-such-dir -var outdir out" +
                             " -var material " + dir + "/snippet.in -var extranote x");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_FALSE(has(r.err, "is not a variable")) << r.err;
  EXPECT_TRUE(has(r.err, "Cannot open file no-such-dir/sample.data")) << r.err;
}

TEST(LabDriver, MissingMaterialFileStopsNamingIt) {
  const LabRun r = scene("nomaterial", "ucs", base_args("out") + " -var material no-such-file.in");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(has(r.err, "Cannot open input script no-such-file.in")) << r.err;
  EXPECT_TRUE(has(read_text(r.dir + "/out/log.lammps"), "no-such-file.in"));
}

// 600 loading steps are far before the peak: the step budget stops the run,
// stop.json gives the reason and no strength, stderr says so; with progsec
// 1e-9 every clock read prints a progress line.
TEST(LabDriver, StepBudgetStopReportsNoStrengthAndProgressReachesStderr) {
  const LabRun r =
      scene("budget", "ucs", base_args("out") + " -var maxsteps 600 -var progsec 1e-9");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string stop = read_text(r.dir + "/out/stop.json");
  EXPECT_TRUE(has(stop, "\"reason\": \"step_budget\"")) << stop;
  EXPECT_TRUE(has(stop, "\"reached_peak\": false")) << stop;
  EXPECT_TRUE(has(stop, "\"peak_stress_pa\": null")) << stop;
  EXPECT_TRUE(has(stop, "\"post80\": null")) << stop;
  EXPECT_EQ(json_number(stop, "final_step"), 600.0);
  EXPECT_TRUE(has(r.err, "in.ucs: stopped by step_budget at step 600")) << r.err;
  EXPECT_TRUE(has(r.err, "no strength")) << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex("in\\.ucs: step \\d+ .*steps/s.*ETA <= \\d+ s")))
      << r.err;
  // plain CSV: the header line, then numbers only
  std::ifstream csv(r.dir + "/out/stress_strain.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "step,time_s,strain_axial,stress_axial_pa,strain_lateral,n_tensile,n_shear");
  int rows = 0;
  while (std::getline(csv, line)) {
    EXPECT_TRUE(std::regex_match(line, std::regex("[-+0-9.eE,]+"))) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 3);  // every 200 steps
  for (const char *f :
       {"peak_particles.vtk", "stop_particles.vtk", "peak_cracks.vtp", "stop_cracks.vtp"})
    EXPECT_TRUE(fs::exists(r.dir + "/out/frames/" + f)) << f;
}

// Preset fast (examples/lab/presets.in): rate 4, dtfac 0.7; the material snippet sets sigma and
// chi; -var chi wins over the snippet and -var rate over the preset.
TEST(LabDriver, PresetAndMaterialSnippetSetParametersAndVarWins) {
  const std::string dir = fresh_dir("snippet-file");
  {
    std::ofstream f(dir + "/mat.in");
    f << "variable sigma index 21e6\nvariable chi index 50\n";
  }
  const LabRun a = scene("preset", "uts",
                         base_args("out") + " -var maxsteps 200 -var preset fast -var material " +
                             dir + "/mat.in -var chi 12");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const std::string tj = read_text(a.dir + "/out/test.json");
  EXPECT_EQ(json_number(tj, "strain_rate_per_s"), 4.0) << tj;
  EXPECT_EQ(json_number(tj, "dtfac"), 0.7) << tj;
  EXPECT_EQ(json_number(tj, "sigma_pa"), 21e6) << tj;
  EXPECT_EQ(json_number(tj, "chi"), 12.0) << tj;
  // hard stop from the material: 3 x the larger of the bond failure strains in tension,
  // sigma (1 + chi) / Eb = 21e6 * 13 / 20e9, and in shear, tau kappab / Eb = 320e6 * 4 / 20e9
  EXPECT_NEAR(json_number(tj, "max_strain"), 3 * 320e6 * 4 / 20e9, 1e-12) << tj;
  const LabRun b = scene("preset-rate", "uts",
                         base_args("out") + " -var maxsteps 200 -var preset fast -var rate 3");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(json_number(read_text(b.dir + "/out/test.json"), "strain_rate_per_s"), 3.0);
}

TEST(LabDriver, RunQuickRefusesUnknownPresetAndMissingMaterial) {
  const std::string dir = fresh_dir("run-quick");
  const std::string base = "cd '" + dir + "' && OUT='" + dir + "/out' EXE='" +
                           softbond_test::softbond_executable() + "' ";
  const std::string q = kRepo + "/examples/berea/run-quick > out.txt 2> err.txt";
  int st = std::system((base + "PRESET=turbo " + q).c_str());
  EXPECT_EQ(WEXITSTATUS(st), 2);
  EXPECT_TRUE(has(read_text(dir + "/err.txt"),
                  "unknown PRESET 'turbo'; accepted: fast standard publication"));
  st = std::system((base + "MATERIAL=/no/such.in " + q).c_str());
  EXPECT_EQ(WEXITSTATUS(st), 2);
  EXPECT_TRUE(has(read_text(dir + "/err.txt"), "MATERIAL file '/no/such.in' not found"));
}

// run-quick on the committed tiny sample (cached as OUT/sample, so no
// genesis): a scene error is printed with its ERROR line and exit code 1; a
// test stopped by its step budget gives no strength and no ratio, exit 3.
LabRun run_quick(const std::string &name, const std::string &env) {
  LabRun r;
  r.dir = fresh_dir(name);
  fs::create_directories(r.dir + "/out");
  fs::copy(kRepo + "/tests/liggghts/data/lab-tiny-cylinder", r.dir + "/out/sample",
           fs::copy_options::recursive);
  const std::string cmd = "cd '" + r.dir + "' && OUT='" + r.dir + "/out' EXE='" +
                          softbond_test::softbond_executable() + "' RENDER=0 " + env + " " + kRepo +
                          "/examples/berea/run-quick > stdout.txt 2> stderr.txt";
  const int st = std::system(cmd.c_str());
  r.exit_code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.out = read_text(r.dir + "/stdout.txt");
  r.err = read_text(r.dir + "/stderr.txt");
  return r;
}

TEST(LabDriver, RunQuickPrintsTheSceneErrorAndExitsOne) {
  const LabRun r = run_quick("run-quick-error", "EXTRA_VARS='-var material /no/such.in'");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(has(r.err, "run-quick: ucs run failed")) << r.err;
  EXPECT_TRUE(has(r.err, "ERROR on proc 0: Cannot open input script /no/such.in")) << r.err;
}

TEST(LabDriver, RunQuickWithoutPeakReportsNoStrengthNoRatioAndExitsThree) {
  const LabRun r = run_quick("run-quick-budget", "EXTRA_VARS='-var maxsteps 400 -var progsec 0'");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  const std::string s = read_text(r.dir + "/out/summary.json");
  EXPECT_TRUE(has(s, "\"ucs_mpa\": null")) << s;
  EXPECT_TRUE(has(s, "\"uts_mpa\": null")) << s;
  EXPECT_TRUE(has(s, "\"ratio\": null")) << s;
  EXPECT_TRUE(has(s, "\"ucs_peak_strain\": null")) << s;
  EXPECT_TRUE(has(r.err, "ucs stopped by step_budget")) << r.err;
  EXPECT_TRUE(has(r.out, "run-quick [4/4] summary")) << r.out;
}

// The time step is dtfac x the critical step the model computes with the bonds in place, the
// smaller of the translational and the rotational one. At kappa = kappab = 1.2 (nu about 0.25
// wants a low stiffness ratio) the rotational step is the shorter one, and the run must take
// its step from it, not from a modulus-only estimate, and so pass the dtSafety guard.
TEST(LabDriver, TimeStepIsDtfacTimesTheRotationalCriticalStepWhenThatIsTheShorterOne) {
  const LabRun r = scene("dt-rotational", "ucs",
                         base_args("out") + " -var maxsteps 400 -var kappa 1.2 -var kappab 1.2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string log = read_text(r.dir + "/out/log.lammps");
  // the bond-installing run 0 (dt = 0) is the second run of material.in: its estimate
  const std::regex re("critical time step (\\S+) s \\(translational (\\S+) s, rotational (\\S+) s");
  std::vector<std::smatch> found;
  for (auto it = std::sregex_iterator(log.begin(), log.end(), re); it != std::sregex_iterator();
       ++it)
    found.push_back(*it);
  ASSERT_GE(found.size(), 2u) << log.substr(0, 4000);
  const double crit = std::stod(found[1][1]), trans = std::stod(found[1][2]),
               rot = std::stod(found[1][3]);
  EXPECT_LT(rot, trans) << "kappab 1.2 must make the rotational step the shorter one";
  EXPECT_EQ(crit, rot);
  const std::string tj = read_text(r.dir + "/out/test.json");
  // printed with 6 significant digits: the step agrees to that
  EXPECT_NEAR(json_number(tj, "timestep_s"), 0.46 * rot, 1e-5 * 0.46 * rot) << tj;
}

// A weak rock: Table 1 with every modulus and strength x 1/100 (Ec = Eb = 0.2 GPa, sigma 0.15
// MPa, tau 3.2 MPa), so the locked-in stress of the packing breaks no bond and the strength is
// about 1/100 of the Berea tiny cylinder's.  Without a stress floor the test stops post-peak
// (with the 1 MPa floor of the former loop it ran to max_strain without a strength).
TEST(LabDriver, WeakRockBelowOneMegapascalStopsPostPeakWithAStrength) {
  const LabRun r = scene("weak", "ucs",
                         base_args("out") +
                             " -var rate 5 -var Ec 0.2e9 -var Eb 0.2e9 -var sigma 0.15e6 -var "
                             "sigsd 0.015e6 -var tau 3.2e6 -var tausd 0.32e6 -var progsec 0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string stop = read_text(r.dir + "/out/stop.json");
  EXPECT_TRUE(has(stop, "\"reason\": \"post_peak\"")) << stop;
  const double peak = json_number(stop, "peak_stress_pa");
  EXPECT_GT(peak, 0.0) << stop;
  EXPECT_LT(peak, 1e6) << "weaker than the former floor";
  EXPECT_EQ(json_number(stop, "n_bonds_broken_before_loading"), 0.0) << stop;
  // the peak is the largest row of the table, the stop the first row below 0.8 of it after it
  const softbond_test::CsvTable t = softbond_test::read_csv(r.dir + "/out/stress_strain.csv");
  const int cs = t.col("stress_axial_pa");
  ASSERT_GE(cs, 0);
  ASSERT_GE(t.rows.size(), 4u);
  double top = -1e300;
  for (const auto &row : t.rows) top = std::max(top, row[cs]);
  EXPECT_EQ(top, peak);
  EXPECT_LT(t.rows.back()[cs], 0.8 * peak);
  EXPECT_GE(t.rows[t.rows.size() - 2][cs], 0.8 * peak);
}

// The quick Berea cylinder's case in small: tau 0.15 MPa (tau/sigma = 0.01) and chi 1000 lose
// most bonds in the free relaxation.  The test refuses to load, naming the count, the share,
// the cause and -var lossok; with -var lossok 1 it loads and reports the same count in
// test.json and stop.json.
TEST(LabDriver, BondLossBeforeLoadingAboveLossmaxRefusesToLoadUnlessLossok) {
  const std::string weak = " -var tau 0.15e6 -var tausd 0.015e6 -var chi 1000 -var progsec 0";
  const LabRun r = scene("bondloss", "ucs", base_args("out") + weak);
  EXPECT_NE(r.exit_code, 0);
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(r.err, m,
                        std::regex("fix softbond/labtest \\(test ucs\\): (\\d+) of (\\d+) bonds "
                                   "\\(([0-9.]+) %\\) broke before loading")))
      << r.err;
  const double lost = std::stod(m[1]), installed = std::stod(m[2]);
  EXPECT_GT(lost / installed, 0.05);
  EXPECT_NEAR(std::stod(m[3]), 100 * lost / installed, 0.05) << "printed with one decimal";
  EXPECT_TRUE(has(r.err, "accepted lossmax 0.05")) << r.err;
  EXPECT_TRUE(has(r.err, "-var lossok 1 loads the specimen anyway")) << r.err;
  const LabRun ok =
      scene("bondloss-ok", "ucs", base_args("out") + weak + " -var lossok 1 -var maxsteps 400");
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const std::string tj = read_text(ok.dir + "/out/test.json");
  const std::string stop = read_text(ok.dir + "/out/stop.json");
  EXPECT_EQ(json_number(tj, "n_bonds"), installed) << tj;
  EXPECT_EQ(json_number(tj, "n_bonds_broken_before_loading"), lost) << tj;
  EXPECT_EQ(json_number(stop, "n_bonds_broken_before_loading"), lost) << stop;
  EXPECT_NEAR(json_number(stop, "bond_loss_share"), lost / installed, 1e-12) << stop;
  // the crack table records those breaks as their own phase (0, before loading)
  const softbond_test::CsvTable cracks = softbond_test::read_csv(ok.dir + "/out/cracks.csv");
  const int cp = cracks.col("phase");
  ASSERT_GE(cp, 0);
  long before = 0;
  for (const auto &row : cracks.rows) before += row[cp] == 0 ? 1 : 0;
  EXPECT_EQ(double(before), lost);
}

// rate 0: the platens stand still (vtkevery 1000: the default interval divides by the rate).
TEST(LabDriver, LoadingThatDoesNotMoveStopsNamingTheStrain) {
  // rate 0 itself is refused by the scene's range check (-var rate, accepted (0, inf)); a
  // rate of 1e-20 /s moves the platens by a strain of about 1e-24 in 200 steps
  const LabRun r = scene("rate0", "ucs",
                         base_args("out") + " -var rate 1e-20 -var vtkevery 1000 -var progsec 0");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(has(r.err,
                  "fix softbond/labtest (test ucs): the loading did not move the platens "
                  "or grips: strain v_ea changed by "))
      << r.err;
  EXPECT_TRUE(has(r.err, "(< 1e-12) in the first check interval (200 steps from step 0)")) << r.err;
  EXPECT_FALSE(fs::exists(r.dir + "/out/stop.json"));
}

// After earlier runs, `run N pre no` skips the set-up, so a fix defined since then would never
// be set up; fix softbond/labtest stops instead.
TEST(LabDriver, FirstRunAfterTheLabFixWithPreNoStopsNamingIt) {
  const LabRun r = lab_fix_deck(
      "preno",
      "fix lab all softbond/labtest test t stress v_sa strain v_ea outdir out maxstrain 1\n"
      "run 400 pre no post no\n");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(has(r.err,
                  "fix softbond/labtest: the run after defining the fix skipped the set-up "
                  "(run N pre no)"))
      << r.err;
}

TEST(LabDriver, ZoneThatIsNotARegionStopsNamingIt) {
  const LabRun r = lab_fix_deck(
      "nozone",
      "fix lab all softbond/labtest test t stress v_sa strain v_ea outdir out maxstrain 1\n"
      "fix_modify lab zone nosuch 1\nrun 400\n");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(has(r.err,
                  "fix softbond/labtest: zone = 'nosuch' is not the ID of a region; accepted: "
                  "the ID of a defined region"))
      << r.err;
}

TEST(LabDriver, StopFractionOutsideItsRangeStopsNamingIt) {
  // the scenes' range check names the -var before the fix sees the value
  const LabRun r = scene("badstopfrac", "uts", base_args("out") + " -var stopfrac 1.5");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(has(r.err, "-var stopfrac = 1.5 is out of range")) << r.err;
}
