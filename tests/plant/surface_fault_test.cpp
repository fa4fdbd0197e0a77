// SPDX-License-Identifier: MIT
// Every surface fault kind of plant/surface_fault.h, through the whole plant.
#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "plant/aircraft_plant.h"
#include "plant_test_util.h"
#include "smac_aircraft.h"

using namespace fdisim::plant;
using namespace fdisim::model;
using namespace fdisim::numerics;
using Catch::Matchers::Contains;
using fdisim::plant::test::kDegToRad;

// Counts heap allocations made through operator new, to show that step() makes none.
namespace {
std::atomic<long> g_allocations{0};
}  // namespace
void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

constexpr std::int64_t kDtNs = 5'000'000;  // the plant's default base step
constexpr double kDt = 0.005;

double max_step_rad(const AircraftPlant::Params& p, int surface) {
  return p.aircraft.surfaces[static_cast<std::size_t>(surface)].rate_limit_radps * kDt;
}

SurfaceFault fault_of(SurfaceFaultKind kind, int surface, std::int64_t start, std::int64_t end) {
  SurfaceFault f;
  f.kind = kind;
  f.surface = surface;
  f.start_step = start;
  f.end_step = end;
  return f;
}

/// Flies `plant` from step 1 to `last`, holding the trim except surface `s`, which gets
/// command(k); records the deflection of surface s at every step (index k).
template <class Command>
std::vector<double> fly(AircraftPlant& plant, const AircraftPlant::Params& p, int s,
                        std::int64_t last, Command command) {
  std::vector<double> d{plant.initial_output().deflection_rad[s]};
  AircraftPlant::Input in = test::hold_initial(p);
  for (std::int64_t k = 1; k <= last; ++k) {
    in.command_rad[s] = command(k);
    d.push_back(plant.step(k, in).deflection_rad[s]);
  }
  return d;
}

/// After a fault ends at `end`, the surface moves toward `command` by at most one rate-limited
/// step per base step and gets there.
void check_resumes(const std::vector<double>& d, std::int64_t end, double command,
                   double max_step) {
  double worst = 0.0;
  for (std::size_t k = static_cast<std::size_t>(end); k < d.size(); ++k) {
    worst = std::max(worst, std::abs(d[k] - d[k - 1]));
  }
  CHECK(worst <= max_step + 1e-12);
  CHECK(d[static_cast<std::size_t>(end)] != d[static_cast<std::size_t>(end) - 1]);
  CHECK(d.back() == Approx(command).margin(1e-9));
}

}  // namespace

SCENARIO("A stuck surface stays put for its fault window, then follows again", "[plant][fault]") {
  GIVEN("the trimmed SMAC plant with elevator1 stuck at +5 deg over steps [100, 300)") {
    AircraftPlant::Params p = test::trimmed_smac_plant();
    SurfaceFault fault;  // kind defaults to stuck
    fault.surface = 2;
    fault.angle_rad = 5.0 * kDegToRad;
    fault.start_step = 100;
    fault.end_step = 300;
    p.faults = {fault};
    AircraftPlant plant(p);
    const double max_step = p.aircraft.surfaces[2].rate_limit_radps * 0.005;

    WHEN("both elevators are commanded to a sine of +-10 deg, then -8 deg from step 300") {
      bool stuck_in_window = true, free_outside = true, mask_right = true, other_followed = true;
      double worst_step_after = 0.0;
      double previous = plant.initial_output().deflection_rad[2];
      double last = 0.0;
      for (std::int64_t k = 1; k <= 500; ++k) {
        AircraftPlant::Input in = test::hold_initial(p);
        const double command =
            k <= 300 ? 10.0 * kDegToRad *
                           std::sin(2.0 * test::kPi * 0.5 * static_cast<double>(k) * 0.005)
                     : -8.0 * kDegToRad;
        in.command_rad[2] = in.command_rad[3] = command;
        const AircraftPlant::Output& out = plant.step(k, in);
        const bool active = k >= 100 && k < 300;
        const double d = out.deflection_rad[2];
        if (active && d != fault.angle_rad) stuck_in_window = false;
        if (!active && d == fault.angle_rad) free_outside = false;
        if (out.stuck_mask != (active ? (1u << 2) : 0u)) mask_right = false;
        if (out.fault_kind[2] != (active ? SurfaceFaultKind::stuck : SurfaceFaultKind::none)) {
          mask_right = false;
        }
        if (k >= 300) worst_step_after = std::max(worst_step_after, std::abs(d - previous));
        if (out.deflection_rad[3] == fault.angle_rad) other_followed = false;
        previous = d;
        last = d;
      }
      THEN("it sits exactly at the stuck angle inside the window and only there") {
        CHECK(stuck_in_window);
        CHECK(free_outside);
        CHECK(mask_right);
        CHECK(other_followed);
      }
      THEN("after the window it moves toward its command, rate limited, and reaches it") {
        CHECK(worst_step_after <= max_step + 1e-12);
        CHECK(worst_step_after > 0.9 * max_step);  // leaving 5 deg for -8 deg hits the rate limit
        CHECK(last == Approx(-8.0 * kDegToRad).epsilon(1e-9));
      }
    }
  }

  GIVEN("a fault from step 0 at an angle beyond the surface's limit") {
    AircraftPlant::Params p = test::trimmed_smac_plant();
    SurfaceFault fault;
    fault.surface = 4;
    fault.angle_rad = 40.0 * kDegToRad;
    p.faults = {fault};
    AircraftPlant plant(p);
    THEN("the surface is stuck at its limit from the initial output on, for good") {
      CHECK(plant.initial_output().deflection_rad[4] == p.aircraft.surfaces[4].max_rad);
      CHECK(plant.initial_output().stuck_mask == (1u << 4));
      AircraftPlant::Input in = test::hold_initial(p);
      in.command_rad[4] = -0.2;
      for (std::int64_t k = 1; k <= 50; ++k) {
        REQUIRE(plant.step(k, in).deflection_rad[4] == p.aircraft.surfaces[4].max_rad);
      }
    }
  }
}

SCENARIO("The plant steps one base step at a time", "[plant]") {
  GIVEN("a plant at step 0") {
    const AircraftPlant::Params p = test::trimmed_smac_plant();
    AircraftPlant plant(p);
    const AircraftPlant::Input in = test::hold_initial(p);
    THEN("skipping or repeating a step is refused") {
      CHECK_THROWS_AS(plant.step(2, in), std::logic_error);
      CHECK(plant.step(1, in).step == 1);
      CHECK_THROWS_AS(plant.step(1, in), std::logic_error);
    }
    THEN("two plants given the same inputs produce bit-identical outputs") {
      AircraftPlant other(p);
      AircraftPlant::Input wiggle = in;
      bool identical = true;
      for (std::int64_t k = 1; k <= 200; ++k) {
        wiggle.command_rad[0] = 0.1 * std::sin(0.05 * static_cast<double>(k));
        const RigidBodyState a = plant.step(k, wiggle).state;
        const RigidBodyState b = other.step(k, wiggle).state;
        identical = identical && test::stacked(a) == test::stacked(b);
      }
      CHECK(identical);
    }
  }
}

SCENARIO("A lock-in-place surface keeps the position it had when the fault began",
         "[plant][fault]") {
  GIVEN("elevator1 locking in place over steps [100, 300) while it follows a sine") {
    AircraftPlant::Params p = test::trimmed_smac_plant();
    p.faults = {fault_of(SurfaceFaultKind::lock_in_place, 2, 100, 300)};
    AircraftPlant plant(p);
    const auto command = [](std::int64_t k) {
      return k < 300
                 ? 10.0 * kDegToRad * std::sin(2.0 * test::kPi * 0.5 * static_cast<double>(k) * kDt)
                 : -8.0 * kDegToRad;
    };
    const std::vector<double> d = fly(plant, p, 2, 500, command);
    THEN("from step 100 to 299 it sits at its position of step 99 (Rupp Eq. 2.2), a moving one") {
      CHECK(d[99] != d[98]);
      bool held = true;
      for (std::size_t k = 100; k < 300; ++k) held = held && d[k] == d[99];
      CHECK(held);
    }
    THEN("from step 300 on it follows its command again, rate limited") {
      check_resumes(d, 300, -8.0 * kDegToRad, max_step_rad(p, 2));
    }
  }
  GIVEN("a lock-in-place fault from step 0") {
    AircraftPlant::Params p = test::trimmed_smac_plant();
    p.faults = {fault_of(SurfaceFaultKind::lock_in_place, 4, 0, INT64_MAX)};
    AircraftPlant plant(p);
    const std::vector<double> d = fly(plant, p, 4, 50, [](std::int64_t) { return 0.2; });
    THEN("the surface stays at its initial deflection") {
      CHECK(std::all_of(d.begin(), d.end(), [&](double x) { return x == d[0]; }));
      CHECK(plant.initial_output().fault_kind[4] == SurfaceFaultKind::lock_in_place);
    }
  }
}

SCENARIO("A floating surface has no aerodynamic effect and trails toward zero", "[plant][fault]") {
  GIVEN("aileron1 floating from step 0 to 400, and the same aircraft with aileron1 removed") {
    AircraftPlant::Params p = test::trimmed_smac_plant();
    p.initial_deflection_rad[0] = 0.0;  // trim has the ailerons at (about) zero anyway
    AircraftPlant::Params without = p;
    SurfaceParams& a1 = without.aircraft.surfaces[0];
    a1.dCX = a1.dCY = a1.dCZ = a1.dCl = a1.dCm = a1.dCn = 0.0;
    p.faults = {fault_of(SurfaceFaultKind::floating, 0, 0, 400)};
    AircraftPlant floating(p), reference(without);

    WHEN("both get the same wild aileron1 command for 400 steps") {
      AircraftPlant::Input in = test::hold_initial(p);
      bool same = true, trails = true, truth = true;
      double worst_moment = 0.0;
      for (std::int64_t k = 1; k < 400; ++k) {
        in.command_rad[0] = 20.0 * kDegToRad * std::sin(0.1 * static_cast<double>(k));
        const AircraftPlant::Output& a = floating.step(k, in);
        const AircraftPlant::Output& b = reference.step(k, in);
        same = same && (test::stacked(a.state) - test::stacked(b.state)).norm() <= 1e-12;
        trails = trails && std::abs(a.deflection_rad[0]) <= 1e-15;  // starts at 0, stays
        truth = truth && a.fault_kind[0] == SurfaceFaultKind::floating &&
                a.effectiveness[0] == 0.0 && a.stuck_mask == 1u && b.effectiveness[0] == 1.0;
        // The model itself: aileron1's position makes no difference at effectiveness 0.
        ControlState u;
        u.deflection_rad = a.deflection_rad;
        u.throttle = a.throttle;
        u.effectiveness = a.effectiveness;
        const ForcesMoments at_zero = floating.model().forces_moments(a.state, u, a.air);
        u.deflection_rad[0] = in.command_rad[0];
        const ForcesMoments at_command = floating.model().forces_moments(a.state, u, a.air);
        worst_moment =
            std::max(worst_moment, (at_zero.moment_B_Nm - at_command.moment_B_Nm).norm());
      }
      THEN("it flies as if the surface were not there, its position at zero") {
        CHECK(same);
        CHECK(trails);
        CHECK(truth);
        CHECK(worst_moment == 0.0);
      }
    }
  }
  GIVEN("elevator1 floating over [50, 250) from a deflected position, then commanded to 5 deg") {
    AircraftPlant::Params p = test::trimmed_smac_plant();
    p.initial_deflection_rad[2] = 10.0 * kDegToRad;
    p.faults = {fault_of(SurfaceFaultKind::floating, 2, 50, 250)};
    AircraftPlant plant(p);
    const std::vector<double> d =
        fly(plant, p, 2, 450, [](std::int64_t) { return 5.0 * kDegToRad; });
    THEN("it trails from where it was toward 0 at most at the rate limit, then resumes") {
      CHECK(d[49] == Approx(5.0 * kDegToRad).margin(1e-4));  // 8 time constants
      bool toward_zero = true;
      for (std::size_t k = 50; k < 250; ++k) {
        toward_zero = toward_zero && std::abs(d[k]) <= std::abs(d[k - 1]) &&
                      std::abs(d[k] - d[k - 1]) <= max_step_rad(p, 2) + 1e-12;
      }
      CHECK(toward_zero);
      CHECK(std::abs(d[249]) < 1e-6);
      CHECK(plant.initial_output().effectiveness[2] == 1.0);
      check_resumes(d, 250, 5.0 * kDegToRad, max_step_rad(p, 2));
    }
  }
}

SCENARIO("A hard-over surface runs to its limit at the rate limit and stays there",
         "[plant][fault]") {
  const HardOverLimit to = GENERATE(HardOverLimit::max, HardOverLimit::min);
  GIVEN(std::string("the rudder going hard over to ") + (to == HardOverLimit::max ? "max" : "min") +
        " over steps [100, 200)") {
    AircraftPlant::Params p = test::trimmed_smac_plant();
    SurfaceFault f = fault_of(SurfaceFaultKind::hard_over, 4, 100, 200);
    f.to = to;
    p.faults = {f};
    AircraftPlant plant(p);
    const SurfaceParams& rudder = p.aircraft.surfaces[4];
    const double limit = to == HardOverLimit::max ? rudder.max_rad : rudder.min_rad;
    const double sign = to == HardOverLimit::max ? 1.0 : -1.0;
    const double max_step = max_step_rad(p, 4);
    const std::vector<double> d = fly(plant, p, 4, 400, [](std::int64_t) { return 0.0; });
    THEN("each step moves it one full rate-limited step until it reaches the limit") {
      const double start = d[99];
      const std::int64_t steps_needed =
          static_cast<std::int64_t>(std::ceil((limit - start) * sign / max_step - 1e-9));
      REQUIRE(steps_needed > 1);
      REQUIRE(steps_needed < 100);
      bool at_rate = true, stays = true;
      for (std::int64_t k = 100; k < 100 + steps_needed - 1; ++k) {
        at_rate = at_rate && d[k] - d[k - 1] == Approx(sign * max_step).epsilon(1e-12);
      }
      for (std::int64_t k = 100 + steps_needed; k < 200; ++k) stays = stays && d[k] == limit;
      CHECK(at_rate);
      CHECK(d[99 + steps_needed] == limit);
      CHECK(d[98 + steps_needed] != limit);
      CHECK(stays);
    }
    THEN("after the fault it returns to its command, rate limited") {
      check_resumes(d, 200, 0.0, max_step);
    }
  }
}

SCENARIO("Loss of effectiveness scales the surface's aerodynamic effect", "[plant][fault]") {
  GIVEN("elevator1 at 40 % effectiveness, and an aircraft whose elevator1 is 40 % as strong") {
    AircraftPlant::Params p = test::trimmed_smac_plant();
    AircraftPlant::Params weak = p;
    SurfaceParams& e1 = weak.aircraft.surfaces[2];
    for (double* c : {&e1.dCX, &e1.dCY, &e1.dCZ, &e1.dCl, &e1.dCm, &e1.dCn}) *c *= 0.4;
    AircraftPlant healthy(p);
    SurfaceFault f = fault_of(SurfaceFaultKind::loss_of_effectiveness, 2, 0, 300);
    f.factor = 0.4;
    p.faults = {f};
    AircraftPlant faulty(p), reference(weak);

    WHEN("all three get the same elevator doublet for 299 steps") {
      AircraftPlant::Input in = test::hold_initial(p);
      const double trim = in.command_rad[2];
      bool moves_as_commanded = true, truth = true;
      double difference_to_weak = 0.0, difference_to_healthy = 0.0;
      for (std::int64_t k = 1; k < 300; ++k) {
        in.command_rad[2] = trim + (k < 100 ? 5.0 : k < 200 ? -5.0 : 0.0) * kDegToRad;
        const AircraftPlant::Output& a = faulty.step(k, in);
        const AircraftPlant::Output& b = reference.step(k, in);
        const AircraftPlant::Output& c = healthy.step(k, in);
        moves_as_commanded = moves_as_commanded && a.deflection_rad[2] == c.deflection_rad[2];
        truth = truth && a.effectiveness[2] == 0.4 &&
                a.fault_kind[2] == SurfaceFaultKind::loss_of_effectiveness;
        difference_to_weak =
            std::max(difference_to_weak, (a.state.omega_B_radps - b.state.omega_B_radps).norm());
        difference_to_healthy =
            std::max(difference_to_healthy, (a.state.omega_B_radps - c.state.omega_B_radps).norm());
      }
      THEN("the surface moves as commanded and acts like one 40 % as strong") {
        CHECK(moves_as_commanded);
        CHECK(truth);
        CHECK(difference_to_weak < 1e-12);
        CHECK(difference_to_healthy > 1e-3);  // the fault does change the flight
      }
      AND_WHEN("the fault ends at step 300") {
        const AircraftPlant::Output& a = faulty.step(300, in);
        THEN("the surface is fully effective again") {
          CHECK(a.effectiveness[2] == 1.0);
          CHECK(a.fault_kind[2] == SurfaceFaultKind::none);
          CHECK(a.stuck_mask == 0u);
        }
      }
    }
  }
}

SCENARIO("An oscillating surface follows its waveform exactly, whatever its command",
         "[plant][fault]") {
  GIVEN("elevator2 with a square wave, offset 1 deg, amplitude 3 deg, period 0.1 s, [50, 250)") {
    AircraftPlant::Params p = test::trimmed_smac_plant();
    SurfaceFault f = fault_of(SurfaceFaultKind::oscillating, 3, 50, 250);
    f.waveform = Waveform::square;
    f.offset_rad = 1.0 * kDegToRad;
    f.amplitude_rad = 3.0 * kDegToRad;
    f.period_ns = 100'000'000;  // 20 base steps
    p.faults = {f};
    AircraftPlant plant(p);
    const std::vector<double> d =
        fly(plant, p, 3, 450, [](std::int64_t) { return -4.0 * kDegToRad; });
    THEN(
        "it is offset + amplitude for the first 10 steps of each period, offset - amplitude "
        "after") {
      bool exact = true;
      for (std::int64_t k = 50; k < 250; ++k) {
        const double expected =
            (k - 50) % 20 < 10 ? f.offset_rad + f.amplitude_rad : f.offset_rad - f.amplitude_rad;
        exact = exact && d[static_cast<std::size_t>(k)] == expected;
      }
      CHECK(exact);
      CHECK(d[50] == 1.0 * kDegToRad + 3.0 * kDegToRad);
      CHECK(d[60] == 1.0 * kDegToRad - 3.0 * kDegToRad);
      check_resumes(d, 250, -4.0 * kDegToRad, max_step_rad(p, 3));
    }
  }
  GIVEN("the rudder with a sine wave, amplitude 2 deg, period 0.4 s, from step 0") {
    AircraftPlant::Params p = test::trimmed_smac_plant();
    SurfaceFault f = fault_of(SurfaceFaultKind::oscillating, 4, 0, INT64_MAX);
    f.waveform = Waveform::sine;
    f.amplitude_rad = 2.0 * kDegToRad;
    f.period_ns = 400'000'000;  // 80 base steps
    p.faults = {f};
    AircraftPlant plant(p);
    const std::vector<double> d = fly(plant, p, 4, 2000, [](std::int64_t) { return 0.3; });
    THEN("it is amplitude * sin(2 pi t / T), t = k dt from integers, at every step") {
      bool exact = true;
      for (std::int64_t k = 0; k <= 2000; ++k) {
        const double phase = static_cast<double>(k % 80) / 80.0;  // t / T, modulo one period
        exact = exact && d[static_cast<std::size_t>(k)] ==
                             f.amplitude_rad * std::sin(6.28318530717958647692 * phase);
      }
      CHECK(exact);
      CHECK(d[0] == 0.0);
      CHECK(d[20] == Approx(2.0 * kDegToRad).epsilon(1e-15));
      CHECK(d[1940] == d[20]);  // no drift after 24 periods
      CHECK(plant.initial_output().fault_kind[4] == SurfaceFaultKind::oscillating);
    }
  }
  GIVEN("a period that is not a whole number of base steps (17.3 ms)") {
    AircraftPlant::Params p = test::trimmed_smac_plant();
    SurfaceFault f = fault_of(SurfaceFaultKind::oscillating, 0, 10, INT64_MAX);
    f.amplitude_rad = 1.0 * kDegToRad;
    f.period_ns = 17'300'000;
    p.faults = {f};
    AircraftPlant plant(p);
    const std::vector<double> d = fly(plant, p, 0, 3000, [](std::int64_t) { return 0.0; });
    THEN("the square wave's sign comes from the integer phase (k - start) dt mod T") {
      bool exact = true;
      for (std::int64_t k = 10; k <= 3000; ++k) {
        const std::int64_t phase_ns = ((k - 10) * kDtNs) % f.period_ns;
        const double expected = 2 * phase_ns < f.period_ns ? f.amplitude_rad : -f.amplitude_rad;
        exact = exact && d[static_cast<std::size_t>(k)] == expected;
      }
      CHECK(exact);
    }
  }
}

SCENARIO("Every fault kind, one after another, reports its ground truth and ends",
         "[plant][fault]") {
  GIVEN("each kind on its own surface over its own window") {
    AircraftPlant::Params p = test::trimmed_smac_plant();
    SurfaceFault stuck = fault_of(SurfaceFaultKind::stuck, 0, 10, 60);
    stuck.angle_rad = 2.0 * kDegToRad;
    SurfaceFault lock = fault_of(SurfaceFaultKind::lock_in_place, 1, 60, 110);
    SurfaceFault floating = fault_of(SurfaceFaultKind::floating, 2, 110, 160);
    SurfaceFault hard_over = fault_of(SurfaceFaultKind::hard_over, 3, 160, 210);
    hard_over.to = HardOverLimit::min;
    SurfaceFault loe = fault_of(SurfaceFaultKind::loss_of_effectiveness, 4, 210, 260);
    loe.factor = 0.25;
    SurfaceFault osc = fault_of(SurfaceFaultKind::oscillating, 0, 260, 310);
    osc.amplitude_rad = 1.0 * kDegToRad;
    osc.period_ns = 50'000'000;
    p.faults = {stuck, lock, floating, hard_over, loe, osc};
    AircraftPlant plant(p);
    AircraftPlant::Input in = test::hold_initial(p);

    THEN("at each step the truth names exactly the active fault, and step() never allocates") {
      bool truth = true;
      const long allocations_before = g_allocations.load();
      for (std::int64_t k = 1; k <= 600; ++k) {
        const AircraftPlant::Output& out = plant.step(k, in);
        std::uint32_t mask = 0;
        for (int i = 0; i < 5; ++i) {
          SurfaceFaultKind expected = SurfaceFaultKind::none;
          for (const SurfaceFault& f : p.faults) {
            if (f.surface == i && f.active_at(k)) expected = f.kind;
          }
          if (expected != SurfaceFaultKind::none) mask |= 1u << i;
          truth = truth && out.fault_kind[static_cast<std::size_t>(i)] == expected;
        }
        truth = truth && out.stuck_mask == mask && out.fault_kind[5] == SurfaceFaultKind::none;
      }
      const long allocations = g_allocations.load() - allocations_before;
      CHECK(truth);
      CHECK(allocations == 0);
      // Long after the last fault everything is back at its (held) trim command.
      const AircraftPlant::Output& out = plant.step(601, in);
      CHECK((out.deflection_rad - p.initial_deflection_rad).cwiseAbs().maxCoeff() < 1e-9);
      CHECK(out.effectiveness == SurfaceVector::Ones(5));
    }
  }
}

SCENARIO("The plant refuses fault parameters that make no sense", "[plant][fault]") {
  const AircraftPlant::Params p = test::trimmed_smac_plant();
  AircraftPlant::Params q = p;
  SurfaceFault f = fault_of(SurfaceFaultKind::loss_of_effectiveness, 1, 0, 10);
  f.factor = 1.0;
  q.faults = {f};
  CHECK_THROWS_WITH(AircraftPlant(q), Contains("faults[0].factor"));
  f = fault_of(SurfaceFaultKind::oscillating, 1, 0, 10);
  q.faults = {f};  // period 0
  CHECK_THROWS_WITH(AircraftPlant(q), Contains("faults[0].period_ns"));
  f = fault_of(SurfaceFaultKind::none, 1, 0, 10);
  q.faults = {f};
  CHECK_THROWS_WITH(AircraftPlant(q), Contains("faults[0].kind"));
  q.faults = {fault_of(SurfaceFaultKind::floating, 1, 0, 10),
              fault_of(SurfaceFaultKind::hard_over, 1, 9, 20)};
  CHECK_THROWS_WITH(AircraftPlant(q), Contains("faults[1]") && Contains("faults[0]"));
  q.faults = {fault_of(SurfaceFaultKind::floating, 1, 0, 10),
              fault_of(SurfaceFaultKind::hard_over, 1, 10, 20)};
  CHECK_NOTHROW(AircraftPlant(q));
}
