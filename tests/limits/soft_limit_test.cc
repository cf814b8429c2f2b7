#include "aprl/limits/soft_limit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "aprl/core/error.h"

namespace aprl {
namespace {

// Small numbers so every value can be checked by hand: A grows 0.2 → 0.6 over 4 steps. Algorithm 1 as
// written (no cooldown, a shrink restarts the ramp), so that each test sees every shrink its surprises ask for.
LimitsSettings Small() {
  LimitsSettings s;
  s.shrink_cooldown = 0;
  s.recovery_steps = 0;
  s.start = 0.2;
  s.end = 0.6;
  s.growth_steps = 4;
  s.shrink_threshold = 1.0;
  s.shrink_factor = 0.9;
  s.reset_interval = 0;
  return s;
}

constexpr double kCalm = 0.0;

TEST(SoftLimitTest, GrowsLinearlyFromStartToEndThenStays) {
  SoftLimit limit(Small());
  EXPECT_DOUBLE_EQ(limit.value(), 0.2);  // i = 0: A_start, the limit of the first action
  // A_curr = (i/4)·0.6 + (1 − i/4)·0.2 after line 6 incremented i.
  const double expected[] = {0.3, 0.4, 0.5, 0.6, 0.6, 0.6};
  for (int step = 0; step < 6; ++step) {
    const SoftLimitEvent e = limit.Observe(kCalm, false, 20);
    EXPECT_NEAR(e.soft_limit, expected[step], 1e-15) << step;
    EXPECT_NEAR(limit.value(), expected[step], 1e-15) << step;  // calm: the same value
    EXPECT_FALSE(e.shrunk);
    EXPECT_FALSE(e.reset_networks);
    EXPECT_EQ(limit.counter(), step + 1);
  }
  EXPECT_EQ(limit.shrinks(), 0);
}

TEST(SoftLimitTest, ShrinksAtThresholdNotBelowAndRestartsFromPointNineA) {
  SoftLimit limit(Small());
  limit.Observe(kCalm, false, 1);                         // 0.3
  EXPECT_FALSE(limit.Observe(0.999, false, 1).shrunk);    // just below Δ_M: 0.4
  const SoftLimitEvent e = limit.Observe(1.0, false, 1);  // at Δ_M (≥): the step's A was 0.5
  EXPECT_TRUE(e.shrunk);
  EXPECT_NEAR(e.soft_limit, 0.5, 1e-15);  // the updates of this step still use A_curr (line 8)
  EXPECT_EQ(limit.counter(), 0);
  EXPECT_NEAR(limit.growth_start(), 0.45, 1e-15);
  EXPECT_NEAR(limit.value(), 0.45, 1e-15);
  EXPECT_EQ(limit.shrinks(), 1);
  // Growth restarts from 0.45 towards 0.6 over 4 steps.
  EXPECT_NEAR(limit.Observe(kCalm, false, 1).soft_limit, 0.25 * 0.6 + 0.75 * 0.45, 1e-15);
  EXPECT_NEAR(limit.Observe(kCalm, false, 1).soft_limit, 0.5 * 0.6 + 0.5 * 0.45, 1e-15);
  // A surprise at i = 3 restarts from 0.9 × A_curr = 0.9 × (0.75·0.6 + 0.25·0.45).
  EXPECT_NEAR(limit.Observe(5.0, false, 1).soft_limit, 0.5625, 1e-15);
  EXPECT_NEAR(limit.value(), 0.9 * 0.5625, 1e-15);
  // A surprise at every step then shrinks geometrically: A_i ← 0.9 × (0.25·0.6 + 0.75·A_i).
  const double a_i = limit.growth_start();
  limit.Observe(5.0, false, 1);
  EXPECT_NEAR(limit.value(), 0.9 * (0.25 * 0.6 + 0.75 * a_i), 1e-15);
}

TEST(SoftLimitTest, ShrinkCooldownTurnsABurstOfSurprisesIntoOneShrinkPerCooldown) {
  LimitsSettings s = Small();
  SoftLimit literal(s);
  s.shrink_cooldown = 10;
  SoftLimit cooled(s);
  std::vector<int> shrink_steps;
  for (int step = 1; step <= 30; ++step) {
    EXPECT_TRUE(literal.Observe(5.0, false, 1).shrunk) << step;  // Algorithm 1: every surprising step
    if (cooled.Observe(5.0, false, 1).shrunk) shrink_steps.push_back(step);
  }
  EXPECT_EQ(shrink_steps, (std::vector<int>{11, 22}));  // i must exceed 10 since growth (re)started
  // After a calm spell longer than the cooldown, the first surprise shrinks at once.
  for (int step = 0; step < 12; ++step) cooled.Observe(kCalm, false, 1);
  EXPECT_TRUE(cooled.Observe(5.0, false, 1).shrunk);
  EXPECT_EQ(cooled.shrinks(), 3);
}

TEST(SoftLimitTest, RestartFromStartIgnoresShrinkFactor) {
  LimitsSettings s = Small();
  s.restart_from_start = true;
  SoftLimit limit(s);
  for (int i = 0; i < 3; ++i) limit.Observe(kCalm, false, 1);
  EXPECT_TRUE(limit.Observe(2.0, false, 1).shrunk);
  EXPECT_DOUBLE_EQ(limit.value(), 0.2);
}

TEST(SoftLimitTest, MinRestartFloorsTheGeometricShrink) {
  LimitsSettings s = Small();
  SoftLimit literal(s);
  s.min_restart = 0.2;
  SoftLimit floored(s);
  // Surprised at every step: A_i ← 0.9 (0.25·0.6 + 0.75·A_i) tends to 0.135/0.325 = 0.415 here; with a slower
  // growth (large N) it tends to 0. The floor keeps A_i ≥ 0.2 either way.
  for (int step = 0; step < 200; ++step) {
    literal.Observe(5.0, false, 1);
    floored.Observe(5.0, false, 1);
  }
  EXPECT_NEAR(literal.growth_start(), 0.135 / 0.325, 1e-9);
  LimitsSettings slow = Small();
  slow.growth_steps = 30000;
  SoftLimit collapsing(slow);
  slow.min_restart = 0.2;
  SoftLimit held(slow);
  for (int step = 0; step < 200; ++step) {
    collapsing.Observe(5.0, false, 1);
    held.Observe(5.0, false, 1);
  }
  EXPECT_LT(collapsing.value(), 1e-3);  // tends to 0.9·(0.6/N)/(1 − 0.9) ≈ 1.8e-4
  EXPECT_NEAR(held.value(), 0.2, 1e-15);
  EXPECT_GE(floored.growth_start(), 0.2);
  // Above the floor the shrink is the plain 0.9·A.
  SoftLimit above(s);
  for (int i = 0; i < 4; ++i) above.Observe(kCalm, false, 1);
  above.Observe(5.0, false, 1);
  EXPECT_NEAR(above.value(), 0.54, 1e-15);
}

TEST(SoftLimitTest, NoShrinkWhenNotAdaptive) {
  LimitsSettings s = Small();
  s.adaptive = false;
  SoftLimit limit(s);
  for (int step = 0; step < 4; ++step) EXPECT_FALSE(limit.Observe(100.0, true, 1).shrunk);
  EXPECT_DOUBLE_EQ(limit.value(), 0.6);
  EXPECT_EQ(limit.shrinks(), 0);
}

TEST(SoftLimitTest, ResetsNetworksAfterCalmStepsTimesUtdExceedInterval) {
  LimitsSettings s = Small();
  s.reset_interval = 10;
  SoftLimit limit(s);
  // i·3 > 10 first at i = 4.
  for (int step = 1; step <= 3; ++step) EXPECT_FALSE(limit.Observe(kCalm, false, 3).reset_networks) << step;
  const SoftLimitEvent e = limit.Observe(kCalm, false, 3);
  EXPECT_TRUE(e.reset_networks);
  EXPECT_NEAR(e.soft_limit, 0.6, 1e-15);  // this step's updates ran at i = 4
  EXPECT_EQ(limit.counter(), 0);
  EXPECT_EQ(limit.resets(), 1);
  EXPECT_DOUBLE_EQ(limit.value(), 0.2);  // i = 0 again: growth restarts from A_i (here A_start)
  // The counter restarted: the next reset is 4 steps later, unless a shrink restarts it first.
  limit.Observe(kCalm, false, 3);
  limit.Observe(2.0, false, 3);  // shrink at i = 2 (A_curr 0.4): i = 0, A_i = 0.36
  for (int step = 1; step <= 3; ++step) EXPECT_FALSE(limit.Observe(kCalm, false, 3).reset_networks) << step;
  EXPECT_TRUE(limit.Observe(kCalm, false, 3).reset_networks);
  EXPECT_EQ(limit.resets(), 2);
  // Growth after the reset restarts from the shrunk A_i, not from A_start.
  EXPECT_NEAR(limit.value(), 0.9 * 0.4, 1e-15);
}

TEST(SoftLimitTest, ResetIntervalZeroNeverResets) {
  SoftLimit limit(Small());
  for (int step = 0; step < 1000; ++step) EXPECT_FALSE(limit.Observe(kCalm, false, 1000).reset_networks);
}

TEST(SoftLimitTest, EmaAtFallsChecksOnlyAtFallsAndRestartsFromStart) {
  LimitsSettings s = Small();
  s.error_signal = "ema_at_falls";
  s.restart_from_start = true;
  SoftLimit limit(s);
  // A huge error without a fall is not even looked at.
  EXPECT_FALSE(limit.Observe(50.0, false, 1).shrunk);
  EXPECT_FALSE(limit.ema_set());
  EXPECT_FALSE(limit.Observe(0.8, true, 1).shrunk);  // first fall: ema = 0.8
  EXPECT_TRUE(limit.ema_set());
  EXPECT_DOUBLE_EQ(limit.ema(), 0.8);
  EXPECT_FALSE(limit.Observe(50.0, false, 1).shrunk);
  EXPECT_DOUBLE_EQ(limit.ema(), 0.8);
  EXPECT_NEAR(limit.value(), 0.2 + 3 * 0.1, 1e-15);
  const SoftLimitEvent e = limit.Observe(1.4, true, 1);  // ema = 0.5·1.4 + 0.5·0.8 = 1.1 > 1
  EXPECT_TRUE(e.shrunk);
  EXPECT_NEAR(e.soft_limit, 0.6, 1e-15);
  EXPECT_FALSE(limit.ema_set());  // unset after the trigger
  EXPECT_DOUBLE_EQ(limit.value(), 0.2);
  EXPECT_EQ(limit.shrinks(), 1);
  // Strictly above: an EMA exactly at the threshold does not trigger.
  EXPECT_FALSE(limit.Observe(1.0, true, 1).shrunk);
  EXPECT_DOUBLE_EQ(limit.ema(), 1.0);
  EXPECT_FALSE(limit.Observe(1.0, true, 1).shrunk);  // 0.5 + 0.5
  EXPECT_TRUE(limit.Observe(1.2, true, 1).shrunk);   // 0.6 + 0.5 = 1.1
}

TEST(SoftLimitTest, EmaAtFallsWithoutRestartFromStartUsesShrinkFactor) {
  LimitsSettings s = Small();
  s.error_signal = "ema_at_falls";
  SoftLimit limit(s);
  limit.Observe(kCalm, false, 1);
  EXPECT_TRUE(limit.Observe(3.0, true, 1).shrunk);  // A_curr = 0.4
  EXPECT_NEAR(limit.value(), 0.36, 1e-15);
}

TEST(SoftLimitTest, SaveAndRestoreContinueIdentically) {
  LimitsSettings s = Small();
  s.error_signal = "ema_at_falls";
  s.reset_interval = 7;
  SoftLimit a(s);
  const double errors[] = {0.3, 2.0, 0.1, 0.9, 1.7, 0.2, 0.4, 3.0, 0.0, 0.5, 1.1, 0.6, 0.2, 0.9, 0.8};
  for (int i = 0; i < 5; ++i) a.Observe(errors[i], i % 2 == 1, 2);
  SoftLimit b(s);
  b.RestoreState(a.SaveState());
  EXPECT_EQ(b.SaveState(), a.SaveState());
  for (int i = 5; i < 15; ++i) {
    const SoftLimitEvent ea = a.Observe(errors[i], i % 3 == 0, 2);
    const SoftLimitEvent eb = b.Observe(errors[i], i % 3 == 0, 2);
    EXPECT_EQ(ea.soft_limit, eb.soft_limit) << i;
    EXPECT_EQ(ea.shrunk, eb.shrunk) << i;
    EXPECT_EQ(ea.reset_networks, eb.reset_networks) << i;
    EXPECT_EQ(a.value(), b.value()) << i;
  }
  EXPECT_EQ(a.shrinks(), b.shrinks());
  EXPECT_EQ(a.resets(), b.resets());
  EXPECT_GT(a.shrinks() + a.resets(), 0);
}

TEST(SoftLimitTest, RestoreRefusesOtherLayouts) {
  SoftLimit limit(Small());
  std::vector<double> state = limit.SaveState();
  EXPECT_EQ(state[0], 5.0);  // layout version first
  state[0] = 99;
  EXPECT_THROW(limit.RestoreState(state), InputError);
  state = limit.SaveState();
  state.push_back(0);
  EXPECT_THROW(limit.RestoreState(state), InputError);
  EXPECT_THROW(limit.RestoreState({}), InputError);
}

TEST(SoftLimitTest, ACheckpointOfLayoutOneStillLoadsWithoutSurpriseStatistics) {
  SoftLimit limit(Small());
  // version, i, A_i, ema, ema_set, shrinks, resets: what checkpoints held before threshold_z
  limit.RestoreState({1, 3, 0.25, 0, 0, 4, 1});
  EXPECT_EQ(limit.counter(), 3);
  EXPECT_EQ(limit.growth_start(), 0.25);
  EXPECT_EQ(limit.shrinks(), 4);
  EXPECT_EQ(limit.SaveState(), (std::vector<double>{5, 3, 0.25, 0, 0, 4, 1, 0, 0, 0, 0, 0, 0, 0}));
  EXPECT_THROW(limit.RestoreState({1, 3, 0.25, 0, 0, 4, 1, 0, 0, 0}), InputError);  // layout 1 has 7 values
}

TEST(SoftLimitTest, ACheckpointOfLayoutTwoLoadsWithTheScheduleAtItsStart) {
  SoftLimit limit(Small());
  // Layout 2: the surprise statistics, but no schedule step j or dip (before recovery_steps).
  limit.RestoreState({2, 3, 0.25, 0, 0, 4, 1, 0.5, 0.25, 7});
  EXPECT_EQ(limit.SaveState(), (std::vector<double>{5, 3, 0.25, 0, 0, 4, 1, 0.5, 0.25, 7, 0, 0, 0, 0}));
  EXPECT_THROW(limit.RestoreState({2, 3, 0.25, 0, 0, 4, 1, 0.5, 0.25, 7, 0, 0}), InputError);
  EXPECT_THROW(limit.RestoreState({5, 3, 0.25, 0, 0, 4, 1, 0.5, 0.25, 7, 0, 1.5, 0, 0}),
               InputError);  // dip > 1
}

TEST(SoftLimitTest, ACheckpointOfLayoutThreeLoadsWithoutARecentSurpriseLevel) {
  SoftLimit limit(Small());
  // Layout 3: j and the dip, but not the recent level of level_shift.
  limit.RestoreState({3, 3, 0.25, 0, 0, 4, 1, 0.5, 0.25, 7, 9, 0.1});
  EXPECT_EQ(limit.SaveState(), (std::vector<double>{5, 3, 0.25, 0, 0, 4, 1, 0.5, 0.25, 7, 9, 0.1, 0, 0}));
  EXPECT_THROW(limit.RestoreState({3, 3, 0.25, 0, 0, 4, 1, 0.5, 0.25, 7, 9, 0.1, 0}), InputError);
}

TEST(SoftLimitTest, ACheckpointOfLayoutFourLoadsWithoutTheStepsSinceAFall) {
  SoftLimit limit(Small());
  // Layout 4: everything but the steps since the last fall of calm_growth.
  limit.RestoreState({4, 3, 0.25, 0, 0, 4, 1, 0.5, 0.25, 7, 9, 0.1, 0.3});
  EXPECT_EQ(limit.SaveState(), (std::vector<double>{5, 3, 0.25, 0, 0, 4, 1, 0.5, 0.25, 7, 9, 0.1, 0.3, 0}));
  EXPECT_THROW(limit.RestoreState({4, 3, 0.25, 0, 0, 4, 1, 0.5, 0.25, 7, 9, 0.1, 0.3, 0}), InputError);
  EXPECT_THROW(limit.RestoreState({5, 3, 0.25, 0, 0, 4, 1, 0.5, 0.25, 7, 9, 0.1, 0.3, -1}), InputError);
}

// calm_growth 3 after 2 steps without a fall: the schedule (0.2 + 0.05·j) moves 3 steps per calm step, one
// on the first steps after a fall.
TEST(SoftLimitTest, CalmGrowthSpeedsTheScheduleWhileTheRobotDoesNotFall) {
  LimitsSettings s = Small();
  s.growth_steps = 8;
  s.recovery_steps = 2;
  s.shrink_threshold = 100;  // no shrinks: only the schedule moves
  s.calm_growth = 3;
  s.calm_steps = 2;
  SoftLimit limit(s);
  EXPECT_NEAR(limit.Observe(kCalm, false, 1).soft_limit, 0.25, 1e-15);  // 1 step since the start: j = 1
  EXPECT_NEAR(limit.Observe(kCalm, false, 1).soft_limit, 0.40, 1e-15);  // 2 calm steps: j = 4
  EXPECT_NEAR(limit.Observe(kCalm, true, 1).soft_limit, 0.45, 1e-15);   // a fall: j = 5
  EXPECT_EQ(limit.steps_since_fall(), 0);
  EXPECT_NEAR(limit.Observe(kCalm, false, 1).soft_limit, 0.50, 1e-15);  // 1 step after it: j = 6
  EXPECT_NEAR(limit.Observe(kCalm, false, 1).soft_limit, 0.60, 1e-15);  // calm again: j = 9, A_end
  EXPECT_EQ(limit.schedule_steps(), 9);
  // non_adaptive keeps the fixed schedule
  s.adaptive = false;
  SoftLimit fixed(s);
  for (int i = 0; i < 4; ++i) fixed.Observe(kCalm, false, 1);
  EXPECT_EQ(fixed.schedule_steps(), 4);
}

// level_shift 1.5: a doubled surprise level shrinks A once, however long it lasts; a single surprising step
// below Δ_M and a falling level do not.
TEST(SoftLimitTest, ALevelShiftShrinksOnceWhereSingleStepsStayBelowTheThreshold) {
  LimitsSettings s = Small();
  s.shrink_threshold = 100.0;  // the single-step rule never fires here
  s.level_shift = 1.5;
  s.threshold_halflife = 50;
  s.level_halflife = 5;
  SoftLimit limit(s);
  auto shrinks_over = [&](int steps, auto surprise) {
    const int64_t before = limit.shrinks();
    for (int step = 0; step < steps; ++step) limit.Observe(surprise(step), false, 1);
    return limit.shrinks() - before;
  };
  // The long-run level first needs 50 counted steps: a doubling before that is not judged.
  EXPECT_EQ(shrinks_over(20, [](int) { return 0.1; }), 0);
  EXPECT_EQ(shrinks_over(20, [](int) { return 0.2; }), 0);
  EXPECT_EQ(shrinks_over(200, [](int step) { return step % 2 ? 0.08 : 0.125; }), 0);  // steady, noisy
  EXPECT_EQ(shrinks_over(200, [](int step) { return step == 7 ? 0.9 : 0.1; }), 0);     // one outlier
  EXPECT_EQ(shrinks_over(300, [](int) { return 0.2; }), 1);                             // the shift
  EXPECT_EQ(shrinks_over(300, [](int) { return 0.1; }), 0);                             // back down
  // The recent level is part of the state: a restored copy decides as the original does.
  SoftLimit copy(s);
  copy.RestoreState(limit.SaveState());
  for (int step = 0; step < 100; ++step) {
    const double surprise = step < 50 ? 0.1 : 0.25;
    EXPECT_EQ(copy.Observe(surprise, false, 1).shrunk, limit.Observe(surprise, false, 1).shrunk) << step;
  }
  EXPECT_EQ(copy.shrinks(), limit.shrinks());
  EXPECT_GT(limit.shrinks(), 1);  // 0.25 after 0.1: a new shift
}

// R = 2: after a shrink A climbs back to the schedule 0.2 → 0.6 (N = 4) in two steps, where Algorithm 1
// restarts a 4-step ramp from the shrunk value.
TEST(SoftLimitTest, RecoveryClimbsBackToTheScheduleInsteadOfRestartingTheRamp) {
  LimitsSettings s = Small();
  s.growth_steps = 8;  // schedule: 0.2 + 0.05·j
  s.recovery_steps = 2;
  SoftLimit limit(s);
  EXPECT_NEAR(limit.Observe(kCalm, false, 1).soft_limit, 0.25, 1e-15);  // before a shrink: the schedule
  EXPECT_NEAR(limit.Observe(kCalm, false, 1).soft_limit, 0.30, 1e-15);
  const SoftLimitEvent e = limit.Observe(5.0, false, 1);  // j = 3: A_curr = 0.35, shrunk to 0.315
  EXPECT_TRUE(e.shrunk);
  EXPECT_NEAR(e.soft_limit, 0.35, 1e-15);
  EXPECT_NEAR(limit.value(), 0.315, 1e-15);
  EXPECT_EQ(limit.counter(), 0);
  // j = 4: S = 0.40, half the dip 0.035 still open; j = 5: closed, back on the schedule.
  EXPECT_NEAR(limit.Observe(kCalm, false, 1).soft_limit, 0.40 - 0.0175, 1e-15);
  EXPECT_NEAR(limit.Observe(kCalm, false, 1).soft_limit, 0.45, 1e-15);
  EXPECT_NEAR(limit.Observe(kCalm, false, 1).soft_limit, 0.50, 1e-15);
  // A shrink inside a dip deepens it: at j = 7 (S 0.55) A 0.495; again at j = 8 (S 0.6, dip half open).
  EXPECT_NEAR(limit.Observe(5.0, false, 1).soft_limit, 0.55, 1e-15);
  const double first = 0.9 * 0.55;
  EXPECT_NEAR(limit.value(), first, 1e-15);
  const double at_j8 = 0.6 - (0.55 - first) / 2;
  EXPECT_NEAR(limit.Observe(5.0, false, 1).soft_limit, at_j8, 1e-15);
  EXPECT_NEAR(limit.value(), 0.9 * at_j8, 1e-15);
  EXPECT_EQ(limit.shrinks(), 3);
}

TEST(SoftLimitTest, ResetKeepsTheOpenDipAndTheLimitUnchanged) {
  LimitsSettings s = Small();
  s.recovery_steps = 4;
  s.reset_interval = 2;  // utd 1: a reset when i reaches 3
  SoftLimit limit(s);
  limit.Observe(kCalm, false, 1);  // j = 1, i = 1: 0.3
  limit.Observe(5.0, false, 1);    // j = 2: 0.4 → 0.36, dip 0.04
  limit.Observe(kCalm, false, 1);  // j = 3, i = 1: 0.5 − 0.03
  limit.Observe(kCalm, false, 1);  // i = 2: 0.6 − 0.02
  const SoftLimitEvent reset = limit.Observe(kCalm, false, 1);  // i = 3 > 2: reset; 0.6 − 0.01
  EXPECT_TRUE(reset.reset_networks);
  EXPECT_NEAR(reset.soft_limit, 0.59, 1e-15);
  EXPECT_NEAR(limit.value(), 0.59, 1e-15);  // the dip left (0.01) now closes over R from here
  EXPECT_NEAR(limit.Observe(kCalm, false, 1).soft_limit, 0.6 - 0.0075, 1e-15);
}

TEST(SoftLimitTest, RecoveryCheckpointContinuesIdentically) {
  LimitsSettings s = Small();
  s.recovery_steps = 3;
  s.growth_steps = 10;
  SoftLimit a(s);
  const double errors[] = {0.1, 2.0, 0.1, 0.2, 3.0, 0.1, 0.1, 2.0, 0.1, 0.1, 0.1, 0.1};
  for (int i = 0; i < 5; ++i) a.Observe(errors[i], false, 1);
  SoftLimit b(s);
  b.RestoreState(a.SaveState());
  for (int i = 5; i < 12; ++i) {
    EXPECT_EQ(a.Observe(errors[i], false, 1).soft_limit, b.Observe(errors[i], false, 1).soft_limit) << i;
  }
  EXPECT_EQ(a.schedule_steps(), 12);
  EXPECT_EQ(b.SaveState(), a.SaveState());
}

TEST(SoftLimitTest, WithoutShrinkAtFallsOnlyASurvivedSurpriseShrinks) {
  LimitsSettings s = Small();
  s.shrink_at_falls = false;
  SoftLimit limit(s);
  EXPECT_FALSE(limit.Observe(5.0, /*fell=*/true, 1).shrunk);
  EXPECT_TRUE(limit.Observe(5.0, /*fell=*/false, 1).shrunk);
}

TEST(SoftLimitTest, ARelativeThresholdFollowsTheSurprisesOwnDistribution) {
  LimitsSettings s = Small();
  s.threshold_z = 2.0;
  s.threshold_halflife = 10;
  SoftLimit limit(s);
  // Until 10 steps have counted, the threshold is Δ_M (1.0); surprises of 2 and 4 all shrink.
  for (int step = 0; step < 10; ++step) {
    const SoftLimitEvent e = limit.Observe(step % 2 ? 4.0 : 2.0, false, 1);
    EXPECT_EQ(e.threshold, 1.0);
    EXPECT_TRUE(e.shrunk);
  }
  for (int step = 0; step < 40; ++step) limit.Observe(step % 2 ? 4.0 : 2.0, false, 1);
  // Then the routine surprises no longer cross it, an outlier does: log 2 and log 4 alternate, so
  // μ ≈ log √8 and σ ≈ log 2 / 2, and exp(μ + 2σ) ≈ √8 · 2 = 5.7.
  const SoftLimitEvent routine = limit.Observe(4.0, false, 1);
  EXPECT_NEAR(routine.threshold, std::sqrt(8.0) * 2.0, 0.6);
  EXPECT_FALSE(routine.shrunk);
  EXPECT_TRUE(limit.Observe(20.0, false, 1).shrunk);
  // The statistics are part of the state.
  SoftLimit copy(s);
  copy.RestoreState(limit.SaveState());
  EXPECT_EQ(copy.Observe(3.0, false, 1).threshold, limit.Observe(3.0, false, 1).threshold);
  // Δ_M stays the floor.
  LimitsSettings calm = s;
  calm.shrink_threshold = 100.0;
  SoftLimit floored(calm);
  for (int step = 0; step < 20; ++step) EXPECT_EQ(floored.Observe(2.0, false, 1).threshold, 100.0);
}

TEST(SoftLimitTest, RejectsSettingsOutOfRange) {
  LimitsSettings s = Small();
  s.start = 0;
  EXPECT_THROW(SoftLimit{s}, std::invalid_argument);
  s = Small();
  s.growth_steps = 0;
  EXPECT_THROW(SoftLimit{s}, std::invalid_argument);
  s = Small();
  s.error_signal = "latest";
  EXPECT_THROW(SoftLimit{s}, std::invalid_argument);
  s = Small();
  s.level_shift = 1.0;  // a level never exceeds itself × 1: 0 or above 1
  EXPECT_THROW(SoftLimit{s}, std::invalid_argument);
  s = Small();
  s.calm_growth = 0.5;
  EXPECT_THROW(SoftLimit{s}, std::invalid_argument);
  s.calm_growth = 2;  // Small() has no schedule to speed (recovery_steps 0)
  EXPECT_THROW(SoftLimit{s}, std::invalid_argument);
  s.recovery_steps = 1;
  EXPECT_NO_THROW(SoftLimit{s});
}

TEST(SoftLimitTest, DefaultsFollowReleasedSchedule) {
  // 0.35 → 0.6 over 30 000 steps: halfway is 0.475.
  SoftLimit limit{LimitsSettings{}};
  SoftLimitEvent e;
  for (int i = 0; i < 15000; ++i) e = limit.Observe(0.0, false, 20);
  EXPECT_NEAR(e.soft_limit, 0.475, 1e-12);
}

TEST(SoftLimitTest, ByDefaultASurpriseShrinksOnlyAfterFiveHundredStepsOfGrowth) {
  SoftLimit limit{LimitsSettings{}};
  EXPECT_FALSE(limit.Observe(5.0, false, 20).shrunk);  // step 1 of growth: within the cooldown
  for (int i = 2; i <= 500; ++i) EXPECT_FALSE(limit.Observe(5.0, false, 20).shrunk) << i;
  EXPECT_TRUE(limit.Observe(5.0, false, 20).shrunk);   // step 501
  EXPECT_FALSE(limit.Observe(5.0, false, 20).shrunk);  // the echo right after it
  EXPECT_EQ(limit.shrinks(), 1);
  // and A climbs back to the schedule (0.35 + 0.25·j/30 000) within 5 000 steps, not a fresh 30 000-step ramp
  for (int i = 0; i < 5000; ++i) limit.Observe(0.0, false, 20);
  EXPECT_NEAR(limit.value(), 0.35 + 0.25 * 5502 / 30000.0, 1e-12);
}

}  // namespace
}  // namespace aprl
