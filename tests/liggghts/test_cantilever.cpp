// PFC's tip-loaded cantilever verification (PFC 7 manual, verification examples), run through
// build/liggghts-softbond: scene tests/liggghts/scenes/cantilever.in, set-up and results in
// doc/verification_cantilever.md.  The reference works in inch-kip units; the scene is SI and
// the values are converted here, exactly.  Every measured value is checked against PFC3D's
// result and printed with the Euler-Bernoulli closed form and the closed form of the chain.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <regex>
#include <string>
#include <vector>

#include "scene_runner.h"

using softbond_test::num;
using softbond_test::read_table;
using softbond_test::run_scene;
using softbond_test::SceneRun;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInch = 0.0254;           // [m]
constexpr double kKip = 4448.2216152605;   // [N]
constexpr double kKsi = 6.894757293168e6;  // [Pa]

// The beam of cantilever.in, in inch-kip units.
constexpr double R = 10.0;                         // sphere radius [in]
constexpr double Rb = 8.0;                         // bond radius, 0.8 R [in]
constexpr double L = 200.0;                        // beam length, centre 1 to centre 11 [in]
constexpr double E = 1e4;                          // bond modulus [ksi]
constexpr double G = 3759.4;                       // bond shear modulus [ksi]
constexpr double A = kPi * Rb * Rb;                // [in^2]
constexpr double I = kPi * Rb * Rb * Rb * Rb / 4;  // [in^4]
constexpr double J = 2 * I;                        // [in^4]
constexpr double kb = E / (2 * R) * I;             // bond bending stiffness knbar I [kip in/rad]
constexpr double kt = G / (2 * R) * J;             // bond twisting stiffness ksbar J [kip in/rad]

// Tip loads.
constexpr double F = 1.0;     // transverse force along +y [kip]
constexpr double M = 100.0;   // bending moment about +z [kip in]
constexpr double T = 2000.0;  // twisting moment about +x [kip in]
constexpr double P = 1000.0;  // axial force [kip]

// PFC3D's results (4-5 significant figures).
constexpr double kPfcDeflection = 1.4512e-1;    // [in]
constexpr double kPfcRotation = 1.2436e-3;      // theta_z [rad]
constexpr double kPfcTwist = 1.6535e-2;         // theta_x [rad]
constexpr double kPfcNormalStress = 0.72117;    // at x = 10 in [ksi]
constexpr double kPfcShearStress = 2.4918;      // [ksi]
constexpr double kPfcTension = 9.9472e-2;       // [in]
constexpr double kPfcCompression = -4.9736e-2;  // [in]

// Agreement with PFC required of every quantity: 0.1 %.  PFC prints 4-5 figures, so its own
// rounding is at most 5e-5 of a value (1.2436e-3), well inside.
constexpr double kPfcTolerance = 1e-3;

// Closed forms of the beam (Euler-Bernoulli, torsion, bar).
constexpr double kEbDeflection = F * L * L * L / (3 * E * I) + M * L * L / (2 * E * I);
constexpr double kEbRotation = F * L * L / (2 * E * I) + M * L / (E * I);
constexpr double kTwist = T * L / (G * J);
constexpr double kNormalStress = (M + F * (L - R)) * Rb / I;  // at the first bond, x = R
constexpr double kShearStress = F / A + T * Rb / J;
constexpr double kTwistShearStress = T * Rb / J;
constexpr double kTension = P * L / (E * A);
// The chain of 10 bonds, solved exactly: the node rotations are the beam's, the deflection
// adds up their trapezoid (-F h^2 L/12EI, h = 2R) and the bonds' shear springs (F L/GA).
constexpr double kChainDeflection =
    kEbDeflection - F * 4 * R * R * L / (12 * E * I) + F * L / (G * A);
// Out-of-plane tip deflection under F, M and T together: T has the component T theta_z(x)
// about the local y axis of the bent beam, so EI uz'' = T theta_z and
// uz(L) = T (M L^3/6 + F L^4/8) / (EI)^2.
constexpr double kOutOfPlane = T * (M * L * L * L / 6 + F * L * L * L * L / 8) / (E * I * E * I);

// The static state of one loaded run, in inch-kip units.
struct Beam {
  SceneRun run;
  double ux = NAN, uy = NAN, uz = NAN;  // tip displacement [in]
  double kinetic = NAN, elastic = NAN;  // residual kinetic, stored elastic energy [J]
  double bend = 0, twist = 0;           // sum |Mb|/kb, -sum Mt/kt over the bonds [rad]
  double sigma_first = NAN;             // normal stress of bond 1-2 [ksi]
  double sigma_max = 0, tau_max = 0;    // over the bonds [ksi]
  double bond_force = 0;                // sum of Fb_n over the bonds [kip]
  double contact_force = 0;             // sum of |F| over the touching pairs [kip]
  int bonds = 0, contacts = 0;
};

void read_bonds(Beam &b) {
  for (const auto &r : read_table(b.run.file("bonds.txt"))) {
    if (r.size() != 8) continue;  // dump header lines
    ++b.bonds;
    if (r[0] == 1 && r[1] == 2) b.sigma_first = r[6] / kKsi;
    b.bond_force += r[2] / kKip;
    b.bend += r[4] / (kKip * kInch) / kb;
    b.twist -= r[5] / (kKip * kInch) / kt;  // Mt acts on the higher ID against its twist
    b.sigma_max = std::max(b.sigma_max, r[6] / kKsi);
    b.tau_max = std::max(b.tau_max, r[7] / kKsi);
  }
}

void read_contacts(Beam &b) {
  for (const auto &r : read_table(b.run.file("contacts.txt"))) {
    if (r.size() != 7 || r[6] <= 0) continue;  // header lines; pairs not overlapping
    ++b.contacts;
    b.contact_force += std::hypot(r[3], r[4], r[5]) / kKip;
  }
}

// Runs cantilever.in with tip loads in kip and kip in, to rest.
Beam load_beam(double f, double m, double t, double p) {
  Beam b;
  b.run = run_scene("cantilever.in", {{"F", num(f * kKip)},
                                      {"M", num(m * kKip * kInch)},
                                      {"T", num(t * kKip * kInch)},
                                      {"P", num(p * kKip)}});
  EXPECT_EQ(b.run.exit_code, 0) << b.run.screen;
  const auto rows = read_table(b.run.file("tip.txt"));
  if (rows.empty()) {
    ADD_FAILURE() << "no tip.txt rows\n" << b.run.screen;
    return b;
  }
  const auto &r = rows.back();
  b.ux = r[1] / kInch, b.uy = r[2] / kInch, b.uz = r[3] / kInch;
  b.kinetic = r[4] + r[5];
  b.elastic = r[6] + r[7];
  read_bonds(b);
  read_contacts(b);
  EXPECT_EQ(b.bonds, 10);
  return b;
}

// Static equilibrium: the kinetic energy left is below 1e-12 of the elastic energy, i.e. the
// remaining vibration has an amplitude of order 1e-6 of the static displacement.
void expect_at_rest(const Beam &b) {
  std::printf("[ at rest  ] residual kinetic energy %.3g J of %.6g J stored (%.2g)\n", b.kinetic,
              b.elastic, b.kinetic / b.elastic);
  EXPECT_LT(b.kinetic, 1e-12 * b.elastic);
}

double rel(double a, double b) { return (a - b) / std::fabs(b); }

// Prints the measured value with PFC's and the closed form; expects PFC's within 0.1 %.
void expect_pfc(const char *what, double measured, double pfc, double closed, const char *unit) {
  std::printf("[ %-24s] %.7g %s; PFC %.5g (%+.2e); closed form %.7g (%+.2e)\n", what, measured,
              unit, pfc, rel(measured, pfc), closed, rel(measured, closed));
  EXPECT_NEAR(measured, pfc, kPfcTolerance * std::fabs(pfc)) << what;
}

// The ratios "timestep dt s = r of it" of the critical time steps cohesion softbond printed.
std::vector<double> dt_ratios(const std::string &screen) {
  std::vector<double> out;
  const std::regex re("timestep [0-9.eE+-]+ s = ([0-9.eE+-]+) of it");
  for (std::sregex_iterator it(screen.begin(), screen.end(), re), end; it != end; ++it)
    out.push_back(std::stod((*it)[1]));
  return out;
}

}  // namespace

TEST(Cantilever, TipForceAndMomentDeflectAndRotateTheTipAsPfc) {
  const Beam b = load_beam(F, M, 0, 0);
  expect_at_rest(b);
  expect_pfc("tip deflection", b.uy, kPfcDeflection, kEbDeflection, "in");
  expect_pfc("tip rotation theta_z", b.bend, kPfcRotation, kEbRotation, "rad");
  expect_pfc("normal stress x = 10 in", b.sigma_first, kPfcNormalStress, kNormalStress, "ksi");
  std::printf("[ chain's closed form     ] %.7g in (%+.2e)\n", kChainDeflection,
              rel(b.uy, kChainDeflection));
  // The chain's closed forms are exact for small rotations; 1e-5 covers the geometric terms
  // (rotation^2 ~ 1.5e-6) and the residual vibration (~1e-6).
  EXPECT_NEAR(b.uy, kChainDeflection, 1e-5 * kChainDeflection);
  EXPECT_NEAR(b.bend, kEbRotation, 1e-5 * kEbRotation);
  EXPECT_NEAR(b.sigma_first, kNormalStress, 1e-5 * kNormalStress);
  EXPECT_EQ(b.sigma_first, b.sigma_max) << "the largest moment is at the fixed end";
  // The tilted bonds carry F sin(theta) ~ 1e-3 kip in tension: the spheres part, so no point
  // contact touches.
  EXPECT_EQ(b.contacts, 0);
  EXPECT_EQ(b.uz, 0.0);
  EXPECT_EQ(b.twist, 0.0);
}

TEST(Cantilever, TipTwistTurnsTheTipByTLOverGJ) {
  const Beam b = load_beam(0, 0, T, 0);
  expect_at_rest(b);
  expect_pfc("tip twist theta_x", b.twist, kPfcTwist, kTwist, "rad");
  // Pure twist about the fixed axis has no geometric term: 1e-6 is the residual vibration.
  EXPECT_NEAR(b.twist, kTwist, 1e-6 * kTwist);
  // PFC's maximum shear stress includes F/A (all tip loads together, next test): alone the
  // twist gives T Rbar/J, 0.2 % less.
  EXPECT_NEAR(b.tau_max, kTwistShearStress, 1e-6 * kTwistShearStress);
  std::printf("[ shear stress, T alone   ] %.7g ksi; T Rbar/J %.7g; PFC (F and T) %.5g (%+.2e)\n",
              b.tau_max, kTwistShearStress, kPfcShearStress, rel(b.tau_max, kPfcShearStress));
  EXPECT_EQ(b.contacts, 0);
  EXPECT_EQ(b.bend, 0.0);
}

TEST(Cantilever, AllTipLoadsTogetherGivePfcsMaximumShearAndNormalStresses) {
  const Beam b = load_beam(F, M, T, 0);
  expect_at_rest(b);
  expect_pfc("max shear stress", b.tau_max, kPfcShearStress, kShearStress, "ksi");
  expect_pfc("max normal stress", b.sigma_max, kPfcNormalStress, kNormalStress, "ksi");
  // Together with F and M the deflection and rotations stay within PFC's 0.1 %.
  expect_pfc("tip deflection (F M T)", b.uy, kPfcDeflection, kEbDeflection, "in");
  expect_pfc("tip rotation (F M T)", b.bend, kPfcRotation, kEbRotation, "rad");
  expect_pfc("tip twist (F M T)", b.twist, kPfcTwist, kTwist, "rad");
  // Second order: the twisting moment, fixed along x, bends the bent beam out of its plane.
  std::printf("[ out of plane (F M T)    ] uz %.5g in; second-order closed form %.5g (%+.2e)\n",
              b.uz, kOutOfPlane, rel(b.uz, kOutOfPlane));
  // 2 %: the chain sums the integral of the closed form over 10 bonds, an error of order
  // (2R/L)^2 = 1 %.
  EXPECT_NEAR(b.uz, kOutOfPlane, 0.02 * kOutOfPlane);
}

TEST(Cantilever, AxialTensionIsCarriedByTheBondsAloneAndStretchesThemByPLOverEA) {
  const Beam b = load_beam(0, 0, 0, P);
  expect_at_rest(b);
  expect_pfc("axial tension", b.ux, kPfcTension, kTension, "in");
  // Linear springs in series: 1e-6 is the residual vibration and round-off.
  EXPECT_NEAR(b.ux, kTension, 1e-6 * kTension);
  EXPECT_EQ(b.contacts, 0) << "the spheres part";
  EXPECT_NEAR(b.bond_force, 10 * P, 1e-6 * 10 * P) << "each bond carries P";
}

TEST(Cantilever, AxialCompressionIsSharedHalfAndHalfByBondsAndPointContacts) {
  const Beam b = load_beam(0, 0, 0, -P);
  expect_at_rest(b);
  expect_pfc("axial compression", b.ux, kPfcCompression, -kTension / 2, "in");
  EXPECT_NEAR(b.ux, -kTension / 2, 1e-6 * kTension / 2);  // as in tension
  ASSERT_EQ(b.contacts, 10);
  // Each of the 10 contacts in parallel with its bond: kn = knbar A, so they carry P/2 each.
  const double share = b.contact_force / (10 * P);
  std::printf("[ point contacts' share   ] %.7f of P (bonds %.7f)\n", share,
              -b.bond_force / (10 * P));
  EXPECT_NEAR(share, 0.5, 1e-6);
  EXPECT_NEAR(b.contact_force - b.bond_force, 10 * P, 1e-6 * 10 * P) << "equilibrium";
  // The time step is half the critical time step of this, the stiffest, state (touching
  // contacts add kn and ks R^2), which the final run 0 prints.
  const auto ratios = dt_ratios(b.run.screen);
  ASSERT_FALSE(ratios.empty()) << b.run.screen;
  EXPECT_NEAR(ratios.back(), 0.5, 0.001);
  EXPECT_LE(*std::max_element(ratios.begin(), ratios.end()), 0.5);
}
