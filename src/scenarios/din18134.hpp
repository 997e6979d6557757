#pragma once
/// The static plate load test as DIN 18134 runs it, without any simulation: the load schedule
/// (preload, first loading in equal steps, unloading, reloading) and the evaluation of the
/// settlements read at the ends of the holds (least-squares parabolas, strain moduli Ev1, Ev2).
/// Pure functions of plain structs, SI units; no Bullet, no world.
///
/// Schedule (times from the start of loading): each step changes the nominal stress linearly
/// from the previous level to its own in change_time, holds it for hold, and the settlement is
/// read at the end of the hold.
///   preload            sigma_pre (the settlement is zeroed at its reading)    cycle 1, branch 0
///   first loading      sigma_max k / steps, k = 1..steps                      cycle 1, branch 0
///   unloading          sigma_max / 2, sigma_max / 4, sigma_pre                cycle 1, branch 1
///   reloading          sigma_max k / steps, k = 1..steps-1 (to the last-but-one step)  cycle 2,
///   branch 0
/// Evaluation (DIN 18134, eq. for Ev): for each loading branch, the least-squares parabola
/// s = a0 + a1 sigma + a2 sigma^2 through the readings of the branch, its starting point included
/// (the preload reading for the first loading, the last unloading reading for the reloading), and
/// Ev = 1.5 r / (a1 + a2 sigma_max) with r the plate radius and sigma_max the largest stress of
/// that branch.
#include <vector>

namespace subgrade::scenarios::din18134 {

/// Parameters of the load schedule.
struct Protocol {
  double sigma_pre = 0.01e6;  ///< preload, nominal stress on the plate [Pa] (DIN: 0.01 MN/m^2)
  double sigma_max =
      0.25e6;     ///< largest stress of the first loading [Pa] (paper: 250 kPa; DIN: 0.5 MN/m^2)
  int steps = 6;  ///< equal load steps of the first loading [-] (DIN: at least 6)
  double change_time = 0.1;  ///< duration of the linear change to each step [s]
  double hold = 0.2;         ///< duration each step is held before the reading [s]
};

/// Fewest first-loading steps: the reloading (to the last-but-one step) must give its parabola
/// three points, its start and two steps.
inline constexpr int kMinSteps = 3;

/// One step of the schedule.
struct Step {
  int cycle = 1;          ///< 1 = first loading and its unloading, 2 = reloading
  int branch = 0;         ///< 0 = loading, 1 = unloading
  bool preload = false;   ///< the preload step (settlement zero)
  double sigma = 0.0;     ///< nominal stress held [Pa]
  double t_change = 0.0;  ///< start of the linear change, from the start of loading [s]
  double t_hold = 0.0;    ///< start of the hold [s]
  double t_read = 0.0;    ///< end of the hold: the settlement is read [s]
};

/// Whether the schedule is well formed: finite positive times, steps >= kMinSteps, and every load
/// step above the preload (sigma_max / steps > sigma_pre and sigma_max / 4 > sigma_pre), so that
/// each step of the loading raises and each step of the unloading lowers the load. The config's
/// validate() reports the problems key by key.
bool isValid(const Protocol& p);

/// The steps in order: preload, first loading, unloading, reloading (1 + steps + 3 + steps - 1).
/// Asserts isValid(p).
std::vector<Step> schedule(const Protocol& p);

/// Time from the start of loading to the last reading [s].
double duration(const std::vector<Step>& s);

/// Nominal stress at time t from the start of loading [Pa]: 0 before, linear during each change,
/// constant during each hold, the last level after the end.
double stressAt(const std::vector<Step>& s, double t);

/// A settlement read at the end of a hold.
struct Reading {
  int cycle = 1;            ///< as Step::cycle
  int branch = 0;           ///< as Step::branch
  double sigma = 0.0;       ///< nominal stress [Pa]
  double settlement = 0.0;  ///< plate settlement since the preload reading, positive down [m]
  double t = 0.0;           ///< time of the reading [s]
};

/// The least-squares parabola of one loading branch and its strain modulus.
struct BranchFit {
  double a0 = 0.0;         ///< [m]
  double a1 = 0.0;         ///< [m/Pa]
  double a2 = 0.0;         ///< [m/Pa^2]
  double sigma_max = 0.0;  ///< largest stress of the branch [Pa]
  double Ev = 0.0;         ///< 1.5 r / (a1 + a2 sigma_max) [Pa]
  int points = 0;          ///< readings fitted [-]
};

/// Fits s = a0 + a1 sigma + a2 sigma^2 to the points (at least 3 with 3 distinct stresses,
/// asserted) and evaluates Ev with plate radius r [m]. The stresses are scaled by their maximum
/// before the QR solve, so the normal matrix's 1e20 spread of magnitudes costs no accuracy.
BranchFit fitBranch(const std::vector<double>& sigma, const std::vector<double>& settlement,
                    double r);

/// The whole evaluation of one test.
struct Evaluation {
  BranchFit first;                    ///< first loading (Ev1)
  BranchFit reload;                   ///< reloading (Ev2)
  double ratio = 0.0;                 ///< Ev2 / Ev1 [-]
  double permanent_settlement = 0.0;  ///< settlement at the end of the unloading [m]
};

/// Evaluates readings in schedule order (cycle 1 branch 0 from the preload on, cycle 1 branch 1,
/// cycle 2 branch 0): the first loading's points are its readings (the preload first), the
/// reloading's the last unloading reading and its own. Asserts at least 3 points per branch.
Evaluation evaluate(const std::vector<Reading>& readings, double r);

}  // namespace subgrade::scenarios::din18134
