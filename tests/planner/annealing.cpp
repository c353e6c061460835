#include "graspdb/planner/annealing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

namespace graspdb {
namespace {

constexpr double pi = std::numbers::pi;

// ---------------------------------------------------------------------------- schedules

TEST(AnnealingSchedule, NamedSetsCarryGraspItsTable) {
  const AnnealingSchedule d = AnnealingSchedule::graspit_default();
  EXPECT_EQ(d.yc, 7.0);
  EXPECT_EQ(d.hc, 7.0);
  EXPECT_EQ(d.ydims, 8.0);
  EXPECT_EQ(d.hdims, 8.0);
  EXPECT_EQ(d.nbr_adj, 1.0);
  EXPECT_EQ(d.err_adj, 1e-6);
  EXPECT_EQ(d.t0, 1e6);
  EXPECT_EQ(d.k0, 30000);

  const AnnealingSchedule l = AnnealingSchedule::loop();
  EXPECT_EQ(l.yc, 7.0);
  EXPECT_EQ(l.hc, 7.0);
  EXPECT_EQ(l.ydims, 8.0);
  EXPECT_EQ(l.hdims, 8.0);
  EXPECT_EQ(l.nbr_adj, 1.0);
  EXPECT_EQ(l.err_adj, 1e-6);
  EXPECT_EQ(l.t0, 1e6);
  EXPECT_EQ(l.k0, 35000);

  const AnnealingSchedule m = AnnealingSchedule::modified();
  EXPECT_EQ(m.yc, 2.38);
  EXPECT_EQ(m.hc, 2.38);
  EXPECT_EQ(m.ydims, 8.0);
  EXPECT_EQ(m.hdims, 8.0);
  EXPECT_EQ(m.nbr_adj, 1e-3);
  EXPECT_EQ(m.err_adj, 0.1);
  EXPECT_EQ(m.t0, 1e3);
  EXPECT_EQ(m.k0, 0);

  const AnnealingSchedule s = AnnealingSchedule::strict();
  EXPECT_EQ(s.yc, 0.72);
  EXPECT_EQ(s.hc, 0.22);
  EXPECT_EQ(s.ydims, 2.0);
  EXPECT_EQ(s.hdims, 2.0);
  EXPECT_EQ(s.nbr_adj, 1.0);
  EXPECT_EQ(s.err_adj, 1.0);
  EXPECT_EQ(s.t0, 10.0);
  EXPECT_EQ(s.k0, 0);

  const AnnealingSchedule o = AnnealingSchedule::online();
  EXPECT_EQ(o.yc, 0.24);
  EXPECT_EQ(o.hc, 0.54);
  EXPECT_EQ(o.ydims, 2.0);
  EXPECT_EQ(o.hdims, 3.0);
  EXPECT_EQ(o.nbr_adj, 1.0);
  EXPECT_EQ(o.err_adj, 1e-2);
  EXPECT_EQ(o.t0, 10.0);
  EXPECT_EQ(o.k0, 100);
}

// GraspIt!'s ANNEAL_DEFAULT (src/EGPlanner/simAnnParams.cpp) worked by hand: T_nbr at
// k = 30000 / 50000 / 70000 is 9.4e-6 / 1.75e-6 / 5.5e-7, and T/ERR_ADJ (the acceptance
// temperature in energy units) is 9.4 / 1.75 / 0.55.
TEST(AnnealingSchedule, DefaultSetMatchesTheWorkedValues) {
  const AnnealingSchedule d = AnnealingSchedule::graspit_default();
  EXPECT_NEAR(d.neighbour_temperature(30000), 9.4e-6, 0.05e-6);
  EXPECT_NEAR(d.neighbour_temperature(50000), 1.75e-6, 0.005e-6);
  EXPECT_NEAR(d.neighbour_temperature(70000), 5.5e-7, 0.05e-7);
  EXPECT_NEAR(d.acceptance_temperature(30000) / d.err_adj, 9.4, 0.05);
  EXPECT_NEAR(d.acceptance_temperature(50000) / d.err_adj, 1.75, 0.005);
  EXPECT_NEAR(d.acceptance_temperature(70000) / d.err_adj, 0.55, 0.005);
  EXPECT_DOUBLE_EQ(d.jump_temperature(50000), d.neighbour_temperature(50000));
}

// STRICT: T_acc at k = 0 / 50 / 100 / 200 is 10 / 2.1 / 1.1 / 0.45; T_nbr at 50 / 200 is
// 0.06 / 4e-4.
TEST(AnnealingSchedule, StrictSetMatchesTheWorkedValues) {
  const AnnealingSchedule s = AnnealingSchedule::strict();
  EXPECT_DOUBLE_EQ(s.acceptance_temperature(0), 10.0);
  EXPECT_NEAR(s.acceptance_temperature(50), 2.1, 0.05);
  EXPECT_NEAR(s.acceptance_temperature(100), 1.1, 0.05);
  EXPECT_NEAR(s.acceptance_temperature(200), 0.45, 0.005);
  EXPECT_NEAR(s.neighbour_temperature(50), 0.06, 0.005);
  EXPECT_NEAR(s.neighbour_temperature(200), 4e-4, 0.5e-4);
}

TEST(AnnealingSchedule, JumpTemperatureScalesByNbrAdj) {
  const AnnealingSchedule m = AnnealingSchedule::modified();
  EXPECT_DOUBLE_EQ(m.jump_temperature(123), 1e-3 * m.neighbour_temperature(123));
  EXPECT_DOUBLE_EQ(m.neighbour_temperature(0), 1e3);
}

TEST(AnnealingSchedule, ValidateNamesTheBadField) {
  EXPECT_NO_THROW(AnnealingSchedule::graspit_default().validate());
  AnnealingSchedule s = AnnealingSchedule::strict();
  s.t0 = 0.0;
  try {
    s.validate();
    FAIL() << "t0 = 0 accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.location(), "t0");
  }
  s = AnnealingSchedule::strict();
  s.ydims = std::nan("");
  EXPECT_THROW(s.validate(), Error);
  s = AnnealingSchedule::strict();
  s.k0 = -1;
  EXPECT_THROW(s.validate(), Error);
}

// --------------------------------------------------------------------- jump distribution

TEST(AnnealingJump, EndpointsAndCentreAreAnalytic) {
  for (double t : {1e-8, 1e-3, 0.5, 1.0, 10.0, 1e6}) {
    EXPECT_EQ(annealing_jump(0.5, t), 0.0) << t;
    EXPECT_NEAR(annealing_jump(0.0, t), -1.0, 1e-12) << t;
    EXPECT_NEAR(annealing_jump(std::nextafter(1.0, 0.0), t), 1.0, 1e-9) << t;
    // y(u) = T((1 + 1/T)^|2u - 1| - 1) at u = 0.8.
    EXPECT_NEAR(annealing_jump(0.8, t), t * (std::pow(1.0 + 1.0 / t, 0.6) - 1.0),
                1e-12 * std::max(1.0, t * std::pow(1.0 + 1.0 / t, 0.6)))
        << t;
  }
}

TEST(AnnealingJump, IsOddAboutOneHalfAndStaysInTheUnitInterval) {
  Rng rng(7);
  for (int i = 0; i < 20000; ++i) {
    const double u = rng.uniform();
    const double t = std::pow(10.0, rng.uniform(-12.0, 3.0));
    const double y = annealing_jump(u, t);
    ASSERT_GE(y, -1.0);
    ASSERT_LE(y, 1.0);
    // u = 1/2 + s and 1/2 - s are exact for these dyadic values.
    const double s = std::ldexp(std::floor(std::ldexp(u - 0.5, 40)), -40);
    EXPECT_EQ(annealing_jump(0.5 + s, t), -annealing_jump(0.5 - s, t));
  }
}

// |y| has CDF P(|y| <= x) = ln(1 + x/T) / ln(1 + 1/T): compare the empirical quantiles, and
// check the mean is ~0 by symmetry.
TEST(AnnealingJump, EmpiricalDistributionMatchesTheAnalyticQuantiles) {
  for (double t : {1e-5, 0.01, 1.0}) {
    Rng rng(11);
    constexpr int n = 40000;
    std::vector<double> magnitudes(n);
    double sum = 0.0;
    for (double& m : magnitudes) {
      const double y = annealing_jump(rng.uniform(), t);
      sum += y;
      m = std::abs(y);
    }
    std::sort(magnitudes.begin(), magnitudes.end());
    // Mean: |y| <= 1, so the sd of the mean is below 1/sqrt(n) = 0.005.
    EXPECT_NEAR(sum / n, 0.0, 0.02) << t;
    for (double q : {0.1, 0.5, 0.9}) {
      const double analytic = t * (std::pow(1.0 + 1.0 / t, q) - 1.0);
      const double lo = t * (std::pow(1.0 + 1.0 / t, q - 0.01) - 1.0);
      const double hi = t * (std::pow(1.0 + 1.0 / t, q + 0.01) - 1.0);
      const double empirical = magnitudes[static_cast<std::size_t>(q * n)];
      EXPECT_GE(empirical, lo) << "T " << t << " q " << q << " analytic " << analytic;
      EXPECT_LE(empirical, hi) << "T " << t << " q " << q << " analytic " << analytic;
    }
  }
}

TEST(AnnealingJump, ConcentratesNearZeroAtSmallTemperature) {
  auto fraction_small = [](double t) {
    Rng rng(3);
    int small = 0;
    for (int i = 0; i < 20000; ++i) small += std::abs(annealing_jump(rng.uniform(), t)) < 0.01;
    return small / 20000.0;
  };
  // P(|y| < 0.01) = ln(1 + 0.01/T) / ln(1 + 1/T): 0.667 at T = 1e-6, 0.0144 at T = 1.
  EXPECT_NEAR(fraction_small(1e-6), std::log1p(1e4) / std::log1p(1e6), 0.015);
  EXPECT_NEAR(fraction_small(1.0), std::log1p(0.01) / std::log1p(1.0), 0.005);
}

TEST(AnnealingJump, DegenerateTemperaturesGiveFiniteJumps) {
  const double inf = std::numeric_limits<double>::infinity();
  for (double t : {0.0, -1.0, 1e-320, std::nan(""), inf, 1e308}) {
    for (double u : {0.0, 0.25, 0.5, 0.75, 0.999999}) {
      const double y = annealing_jump(u, t);
      EXPECT_TRUE(std::isfinite(y)) << t << " " << u;
      EXPECT_LE(std::abs(y), 1.0);
    }
  }
  // T -> 0: every draw but the very ends lands (numerically) at 0.
  EXPECT_LT(std::abs(annealing_jump(0.75, 0.0)), 1e-100);
  Rng rng(1);
  for (double c : {-1.0, -0.3, 0.0, 0.4, 1.0}) {
    for (double t : {0.0, 1e-320, std::nan(""), inf}) {
      const double y = annealing_biased_jump(c, 0.5, t, rng);
      EXPECT_TRUE(std::isfinite(y)) << c << " " << t;
      EXPECT_LE(std::abs(y), 1.0);
    }
  }
}

TEST(AnnealingBiasedJump, FullConfidenceLandsExactlyOnTheTarget) {
  Rng rng(5);
  for (double t : {1e-6, 0.06, 1.0, 10.0}) {
    for (double c : {-1.0, -0.37, 0.0, 0.02, 0.5, 1.0}) {
      EXPECT_NEAR(annealing_biased_jump(c, 1.0, t, rng), c, 1e-9) << t << " " << c;
    }
    EXPECT_NEAR(annealing_biased_jump(3.0, 1.0, t, rng), 1.0, 1e-9);  // c clipped
  }
}

TEST(AnnealingBiasedJump, MeanHasTheSignOfTheOffset) {
  for (double t : {4e-4, 0.06, 1.0}) {
    for (double c : {-0.8, -0.2, 0.2, 0.8}) {
      for (double confidence : {0.5, 0.65}) {
        Rng rng(9);
        double sum = 0.0;
        for (int i = 0; i < 10000; ++i) sum += annealing_biased_jump(c, confidence, t, rng);
        const double mean = sum / 10000.0;
        EXPECT_GT(mean * c, 0.0) << "T " << t << " c " << c << " conf " << confidence;
      }
    }
    // c = 0 is symmetric.
    Rng rng(9);
    double sum = 0.0;
    for (int i = 0; i < 20000; ++i) sum += annealing_biased_jump(0.0, 0.5, t, rng);
    EXPECT_NEAR(sum / 20000.0, 0.0, 0.02) << t;
  }
}

// ------------------------------------------------------------------------- neighbours

TEST(AnnealingVariable, ValidateRefusesBadDescriptions) {
  EXPECT_NO_THROW((AnnealingVariable{-1.0, 1.0, 0.5, false, false, 0.5}.validate()));
  EXPECT_THROW((AnnealingVariable{1.0, 1.0, 0.5}.validate()), Error);
  EXPECT_THROW((AnnealingVariable{0.0, 1.0, 0.0}.validate()), Error);
  EXPECT_THROW((AnnealingVariable{0.0, std::nan(""), 1.0}.validate()), Error);
  EXPECT_THROW((AnnealingVariable{0.0, 1.0, 1.0, false, false, 1.5}.validate()), Error);
  try {
    AnnealingVariable{0.0, 1.0, -1.0}.validate("theta");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.location(), "theta");
  }
}

TEST(AnnealingNeighbour, ResamplingKeepsEveryProposalInRange) {
  // GraspIt!'s axis-angle translation: [-250, 350] mm with max jump 150 (a bound near the
  // jump size, so many proposals leave the range and are resampled).
  const AnnealingVariable tz{-250.0, 350.0, 150.0};
  const AnnealingVariable alpha{0.0, pi, pi / 2};
  Rng rng(21);
  double z = 349.0;
  double a = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const double t = std::pow(10.0, rng.uniform(-6.0, 1.0));
    z = annealing_neighbour(tz, z, t, rng);
    a = annealing_neighbour(alpha, a, t, rng);
    ASSERT_GE(z, tz.lower);
    ASSERT_LE(z, tz.upper);
    ASSERT_GE(a, alpha.lower);
    ASSERT_LE(a, alpha.upper);
  }
}

TEST(AnnealingNeighbour, CircularVariablesWrapInsteadOfResampling) {
  const AnnealingVariable phi{-pi, pi, pi / 2, true};
  Rng rng(4);
  bool crossed = false;
  double v = 3.1;
  for (int i = 0; i < 20000; ++i) {
    const double next = annealing_neighbour(phi, v, 1.0, rng);
    ASSERT_GE(next, -pi);
    ASSERT_LT(next, pi);
    crossed = crossed || std::abs(next - v) > pi;  // went round through +-pi
    v = next;
  }
  EXPECT_TRUE(crossed);
  EXPECT_DOUBLE_EQ(detail::wrap_into(pi + 0.5, -pi, pi), -pi + 0.5);
  EXPECT_DOUBLE_EQ(detail::wrap_into(-pi - 0.5, -pi, pi), pi - 0.5);
  EXPECT_DOUBLE_EQ(detail::wrap_into(7.0 * pi + 0.25, -pi, pi), -pi + 0.25);
  // The circular offset goes the shorter way round.
  EXPECT_NEAR(phi.offset(3.0, -3.0), 2.0 * pi - 6.0, 1e-12);
  EXPECT_NEAR(phi.offset(-3.0, 3.0), 6.0 - 2.0 * pi, 1e-12);
}

TEST(AnnealingNeighbour, FixedVariablesNeverMove) {
  const AnnealingVariable fixed{0.0, 1.0, 1.0, false, true};
  Rng rng(2);
  for (int i = 0; i < 100; ++i) {
    EXPECT_EQ(annealing_neighbour(fixed, 0.3, 1.0, rng), 0.3);
    EXPECT_EQ(annealing_biased_neighbour(fixed, 0.3, 0.9, 1.0, rng), 0.3);
  }
}

TEST(AnnealingNeighbour, UnreachableTargetTerminatesInRange) {
  // Full confidence toward a target beyond the upper bound: every draw leaves the range, so
  // the capped resampling clamps onto the bound.
  const AnnealingVariable v{0.0, 1.0, 1.0, false, false, 1.0};
  Rng rng(8);
  EXPECT_EQ(annealing_biased_neighbour(v, 0.5, 10.0, 0.1, rng), 1.0);
  // Partial confidence: still in range, and pulled upward on average.
  const AnnealingVariable w{0.0, 1.0, 1.0, false, false, 0.5};
  double sum = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const double next = annealing_biased_neighbour(w, 0.5, 10.0, 0.1, rng);
    ASSERT_GE(next, 0.0);
    ASSERT_LE(next, 1.0);
    sum += next;
  }
  EXPECT_GT(sum / 2000.0, 0.5);
}

// ----------------------------------------------------------------------------- engine

using Sa2 = SimulatedAnnealing<2>;
using Sa4 = SimulatedAnnealing<4>;

Sa2::Variables rastrigin_box() {
  return {AnnealingVariable{-5.12, 5.12, 2.5}, AnnealingVariable{-5.12, 5.12, 2.5}};
}

// 2-D Rastrigin with its global minimum 0 moved to (1.3, -0.7): local minima at every
// integer offset, barriers of about 10 to 20 energy units between them.
double rastrigin(const Sa2::State& x) {
  const Eigen::Vector2d s(1.3, -0.7);
  double e = 20.0;
  for (int i = 0; i < 2; ++i) {
    const double d = x[i] - s[i];
    e += d * d - 10.0 * std::cos(2.0 * pi * d);
  }
  return e;
}

TEST(SimulatedAnnealing, FindsTheMinimumOfAShiftedQuadratic) {
  const AnnealingVariable box{-10.0, 10.0, 5.0};
  const Sa4::State minimum(2.0, -3.5, 0.25, 7.0);
  // Scaled like GraspIt!'s contact energy (1-100 units) for ANNEAL_DEFAULT.
  auto energy = [&](const Sa4::State& x) { return 100.0 * (x - minimum).squaredNorm(); };
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Sa4 sa(AnnealingSchedule::graspit_default(), {box, box, box, box}, Sa4::State::Zero(), seed);
    double best = sa.energy();
    Sa4::State best_state = sa.state();
    while (sa.step_count() < 70000) {
      const AnnealingStep r = sa.step(energy);
      ASSERT_NE(r.outcome, AnnealingOutcome::fail);
      if (r.jumped() && sa.energy() < best) {
        best = sa.energy();
        best_state = sa.state();
      }
    }
    EXPECT_LT((best_state - minimum).norm(), 0.05) << seed;
    EXPECT_LT((sa.state() - minimum).norm(), 0.5) << seed;
  }
}

TEST(SimulatedAnnealing, FindsTheGlobalMinimumOfARastriginFunction) {
  // The global basin is reached from a corner for almost every seed; require 18 of 20.
  int found = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    Sa2 sa(AnnealingSchedule::graspit_default(), rastrigin_box(), Sa2::State(-5.0, 5.0), seed);
    double best = std::numeric_limits<double>::infinity();
    Sa2::State best_state = sa.state();
    while (sa.step_count() < 70000) {
      sa.step(rastrigin);
      if (sa.energy() < best) {
        best = sa.energy();
        best_state = sa.state();
      }
    }
    found += (best_state - Sa2::State(1.3, -0.7)).norm() < 0.05;
  }
  EXPECT_GE(found, 18);
}

TEST(SimulatedAnnealing, NeverEntersAnIllegalRegion) {
  // Legal: outside the disc of radius 2 about the origin; the minimum (0, 0) is inside it,
  // so the search presses against the disc. The energy is asked only of legal states.
  const AnnealingVariable box{-5.0, 5.0, 3.0};
  auto legal = [](const Sa2::State& x) { return x.squaredNorm() >= 4.0; };
  bool asked_illegal = false;
  auto energy = [&](const Sa2::State& x) {
    asked_illegal = asked_illegal || !legal(x);
    return x.squaredNorm();
  };
  Sa2 sa(AnnealingSchedule::strict(), {box, box}, Sa2::State(4.0, 4.0), 17);
  int evaluations = 0;
  for (int i = 0; i < 5000; ++i) {
    const AnnealingStep r = sa.step(energy, legal);
    evaluations += r.energy_evaluations;
    ASSERT_TRUE(legal(sa.state()));
    ASSERT_LE(r.legality_checks, Sa2::max_attempts);
  }
  EXPECT_FALSE(asked_illegal);
  EXPECT_GT(evaluations, 1000);
  EXPECT_NEAR(sa.state().norm(), 2.0, 0.1);  // pressed against the disc
}

TEST(SimulatedAnnealing, FailedStepsDoNotAdvanceTheCounter) {
  const AnnealingVariable box{-1.0, 1.0, 1.0};
  Sa2 sa(AnnealingSchedule::strict(), {box, box}, Sa2::State(0.5, 0.5), 3, 7.0);
  int energy_calls = 0;
  const AnnealingStep r =
      sa.step([&](const Sa2::State&) { return ++energy_calls, 0.0; },
              [](const Sa2::State&) { return false; });
  EXPECT_EQ(r.outcome, AnnealingOutcome::fail);
  EXPECT_EQ(r.legality_checks, 11);
  EXPECT_EQ(r.energy_evaluations, 0);
  EXPECT_TRUE(std::isnan(r.candidate_energy));
  EXPECT_EQ(energy_calls, 0);
  EXPECT_EQ(sa.step_count(), 0);
  EXPECT_EQ(sa.state(), Sa2::State(0.5, 0.5));
  EXPECT_EQ(sa.energy(), 7.0);
  // A legal step advances it.
  sa.step([](const Sa2::State&) { return 1.0; });
  EXPECT_EQ(sa.step_count(), 1);
}

TEST(SimulatedAnnealing, AcceptsUphillMovesWithTheMetropolisProbability) {
  // Constant acceptance temperature (HC = 0): T_acc = T0 = 2, ERR_ADJ = 0.5, so an uphill
  // step of 1 energy unit is accepted with probability exp(-0.5 / 2) = 0.7788.
  AnnealingSchedule s = AnnealingSchedule::strict();
  s.hc = 0.0;
  s.t0 = 2.0;
  s.err_adj = 0.5;
  const AnnealingVariable box{-1.0, 1.0, 1.0};
  Sa2 sa(s, {box, box}, Sa2::State::Zero(), 12, 0.0);
  int jumps = 0;
  constexpr int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double before = sa.energy();
    const AnnealingStep r = sa.step([&](const Sa2::State&) { return sa.energy() + 1.0; });
    jumps += r.jumped();
    EXPECT_EQ(sa.energy(), r.jumped() ? before + 1.0 : before);
  }
  EXPECT_NEAR(jumps / double(n), std::exp(-0.25), 0.01);
  // Downhill (and level) moves are always taken.
  for (int i = 0; i < 100; ++i) {
    EXPECT_TRUE(sa.step([&](const Sa2::State&) { return sa.energy() - 1.0; }).jumped());
    EXPECT_TRUE(sa.step([&](const Sa2::State&) { return sa.energy(); }).jumped());
  }
  // A NaN energy is never accepted.
  for (int i = 0; i < 100; ++i) {
    EXPECT_FALSE(sa.step([](const Sa2::State&) { return std::nan(""); }).jumped());
  }
}

TEST(SimulatedAnnealing, UnevaluatedStartAcceptsTheFirstFiniteCandidate) {
  const AnnealingVariable box{-1.0, 1.0, 1.0};
  Sa2 sa(AnnealingSchedule::graspit_default(), {box, box}, Sa2::State::Zero(), 1);
  EXPECT_TRUE(std::isinf(sa.energy()));
  const AnnealingStep r = sa.step([](const Sa2::State&) { return 1e7; });
  EXPECT_TRUE(r.jumped());
  EXPECT_EQ(sa.energy(), 1e7);
  EXPECT_EQ(r.candidate_energy, 1e7);
}

TEST(SimulatedAnnealing, SameSeedSameTrajectoryAndDifferentSeedsDiffer) {
  auto run = [](std::uint64_t seed) {
    Sa2 sa(AnnealingSchedule::strict(), rastrigin_box(), Sa2::State(-5.0, 5.0), seed);
    std::vector<double> trajectory;
    for (int i = 0; i < 200; ++i) {
      sa.step(rastrigin);
      trajectory.push_back(sa.state()[0]);
      trajectory.push_back(sa.state()[1]);
      trajectory.push_back(sa.energy());
    }
    return trajectory;
  };
  EXPECT_EQ(run(42), run(42));
  EXPECT_NE(run(42), run(43));
}

TEST(SimulatedAnnealing, ResetReturnsTheCounterToK0AndKeepsTheState) {
  Sa2 sa(AnnealingSchedule::graspit_default(), rastrigin_box(), Sa2::State(-5.0, 5.0), 6);
  const double t_start = sa.jump_temperature();
  for (int i = 0; i < 500; ++i) sa.step(rastrigin);
  EXPECT_EQ(sa.step_count(), 30500);
  EXPECT_LT(sa.jump_temperature(), t_start);
  const Sa2::State state = sa.state();
  const double energy = sa.energy();
  sa.reset();
  EXPECT_EQ(sa.step_count(), 30000);
  EXPECT_EQ(sa.jump_temperature(), t_start);
  EXPECT_EQ(sa.acceptance_temperature(),
            AnnealingSchedule::graspit_default().acceptance_temperature(30000));
  EXPECT_EQ(sa.state(), state);
  EXPECT_EQ(sa.energy(), energy);
}

TEST(SimulatedAnnealing, TargetPullsAFlatSearchTowardIt) {
  // A flat energy accepts every move, so the state follows the proposal distribution alone.
  // With a target (confidence 0.65, as the GuidedPlanner's children) it hovers about the
  // target (the truncated normal keeps heavy tails, so it never settles exactly); without
  // one it freezes wherever the cooling leaves it. The circular target is reached the short
  // way round, from -3 across +-pi to 3.
  const AnnealingVariable x{-10.0, 10.0, 4.0, false, false, 0.65};
  const AnnealingVariable phi{-pi, pi, pi / 2, true, false, 0.65};
  const Sa2::State target(6.0, 3.0);
  auto flat = [](const Sa2::State&) { return 0.0; };
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  double plain_x = 0.0;
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    Sa2 biased(AnnealingSchedule::strict(), {x, phi}, Sa2::State(-8.0, -3.0), seed);
    biased.set_target(target);
    Sa2 plain(AnnealingSchedule::strict(), {x, phi}, Sa2::State(-8.0, -3.0), seed);
    std::vector<double> dx, dphi, plain_dx;
    for (int i = 0; i < 2000; ++i) {
      biased.step(flat);
      plain.step(flat);
      if (i < 1000) continue;  // the second half, once cold
      dx.push_back(std::abs(biased.state()[0] - target[0]));
      dphi.push_back(std::abs(phi.offset(biased.state()[1], target[1])));
      plain_dx.push_back(std::abs(plain.state()[0] - target[0]));
    }
    EXPECT_LT(median(dx), 1.2) << seed;    // 0.3 max jumps
    EXPECT_LT(median(dphi), 0.5) << seed;  // 0.3 max jumps
    plain_x += median(plain_dx) / 5.0;
  }
  EXPECT_GT(plain_x, 3.0);
  Sa2 sa(AnnealingSchedule::strict(), {x, phi}, Sa2::State::Zero(), 1);
  sa.set_target(1, 2.0);
  EXPECT_FALSE(sa.has_target(0));
  EXPECT_TRUE(sa.has_target(1));
  EXPECT_EQ(sa.target()[1], 2.0);
  sa.clear_target();
  EXPECT_FALSE(sa.has_target(1));
}

TEST(SimulatedAnnealing, RefusesBadStartsAndTargets) {
  const AnnealingVariable box{-1.0, 1.0, 1.0};
  const AnnealingVariable phi{-pi, pi, 1.0, true};
  EXPECT_THROW(Sa2(AnnealingSchedule::strict(), {box, box}, Sa2::State(2.0, 0.0), 1), Error);
  EXPECT_THROW(Sa2(AnnealingSchedule::strict(), {box, AnnealingVariable{1.0, 0.0, 1.0}},
                   Sa2::State::Zero(), 1),
               Error);
  AnnealingSchedule bad = AnnealingSchedule::strict();
  bad.err_adj = 0.0;
  EXPECT_THROW(Sa2(bad, {box, box}, Sa2::State::Zero(), 1), Error);
  // A circular start outside the period is wrapped, not refused.
  Sa2 sa(AnnealingSchedule::strict(), {box, phi}, Sa2::State(0.0, pi + 0.5), 1);
  EXPECT_NEAR(sa.state()[1], -pi + 0.5, 1e-12);
  EXPECT_THROW(sa.set_target(2, 0.0), Error);
  EXPECT_THROW(sa.set_target(0, std::nan("")), Error);
  EXPECT_THROW(sa.set_state(Sa2::State(0.0, std::nan("")), 0.0), Error);
}

}  // namespace
}  // namespace graspdb
