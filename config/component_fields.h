// SPDX-License-Identifier: MIT
#pragma once

// The tables of the scenario's sections (fields/field.h): `components:`, `wind:` and
// `test_inputs:` (faults: fault_fields.h). The reader, the writer of the resolved scenario and
// `fdisim describe` walk them; what one entry cannot check alone (a surface the aircraft has, a
// sensor name that is no channel's) scenario_file.cpp checks after the read.

#include "config/scenario.h"
#include "config/sensor_channels.h"
#include "config/yaml_reader.h"
#include "fields/field.h"

namespace fdisim::config {

/// 1 .. 10^6 base steps.
inline fields::Range rate_divider_range() { return fields::in_range(1, 1'000'000); }

template <class V>
void visit_fields(V& v, PlantConfig& p) {
  v.field({"substeps", "", "RK4 substeps per base step", fields::in_range(1, 1000)}, p.substeps);
}

/// `sigma` is in the channel's file unit, so it follows `channel`.
template <class V>
void visit_fields(V& v, ExtraSensorSpec& e) {
  using fields::Field;
  v.field(Field{"name", "", "unique, not a channel name; faults name it (sensor: p2)"}
              .a_name()
              .must_be_given(),
          e.name);
  v.field(Field{"channel", "", "the channel it measures"}.one_of(channel_names()).must_be_given(),
          e.channel);
  v.field(
      Field{"sigma", kChannelUnit, "its white noise's standard deviation", fields::non_negative()}
          .scaled(channel_scale(e.channel))
          .defaults_to("the channel's primary sigma"),
      e.sigma);
}

template <class V>
void visit_fields(V& v, SensorsConfig& s) {
  using fields::Field;
  v.field({"rate_divider", "base steps", "runs at every Nth base step", rate_divider_range()},
          s.rate_divider);
  v.field({"noise", "", "white Gaussian noise on the readings"}, s.noise);
  v.group({"sigma", "", "the noise's standard deviation per kind of sensor"}, s.sigma);
  // Left out when empty, so that scenarios without them keep their text (and run id).
  v.list(Field{"extra", "", "redundant sensors, at most 8 (see Redundant sensors)"}
             .omitted_when_empty(),
         s.extra);
}

/// `reference` and `gains` are written only when given (AutopilotConfig::*_given), so that a
/// scenario without them keeps its text and run id; the describer shows them all.
template <class V>
void visit_fields(V& v, AutopilotConfig& a) {
  v.field({"rate_divider", "base steps", "runs at every Nth base step", rate_divider_range()},
          a.rate_divider);
  v.group({"reference", "", "what the autopilot holds; absent: initial.trim"}, a.reference);
  v.field({"reconfigure", "", "re-allocate around a surface the active diagnoser isolated"},
          a.reconfigure);
  v.group({"gains", "", "the loop gains (control/autopilot.h)"}, a.gains);
}

template <class V>
void visit_fields(V& v, MracConfig& m) {
  using fields::Field;
  v.field({"rate_divider", "base steps", "runs at every Nth base step", rate_divider_range()},
          m.rate_divider);
  v.field(Field{"group", "", "the surface group it takes over"}.one_of(
              {"aileron", "elevator", "rudder"}),
          m.group);
  v.field(Field{"reference", "", "pitch reference: hold (0), step (from start_s), sine"}.one_of(
              {"hold", "step", "sine"}),
          m.reference);
  v.field({"amplitude_rad", "rad", "amplitude of the step or sine", fields::in_range(-0.5, 0.5)},
          m.amplitude_rad);
  v.field({"start_s", "s", "start of the step", fields::non_negative()}, m.start_s);
  v.field({"omega_radps", "rad/s", "frequency of the sine", fields::positive()}, m.omega_radps);
  const fields::Range negative{-std::numeric_limits<double>::infinity(), 0.0, false, true};
  v.field({"P_m_roots", "1/s", "reference model poles (Rupp Eq. 2.70), not empty", negative},
          m.P_m_roots);
  v.field({"Lambda_roots", "1/s", "ASG poles (Rupp Eq. 2.73), not empty", negative},
          m.Lambda_roots);
  v.field(
      {"reduce_order", "", "balanced truncation order; 0: the full model", fields::in_range(0, 3)},
      m.reduce_order);
  v.field({"Gamma", "", "adaptation gain, every diagonal entry (Eq. 2.75)", fields::non_negative()},
          m.Gamma);
  v.field({"gamma", "", "k1 law gain (Eq. 2.59), extended error only", fields::non_negative()},
          m.gamma);
  v.field({"initial_error", "", "theta(0) = (1 + initial_error) theta* (Fig. 11: 0.5)",
           fields::in_range(-0.9, 10.0)},
          m.initial_error);
  v.field({"adapt", "", "false: theta fixed at theta(0)"}, m.adapt);
  v.field({"projection", "", "theta projected onto the box the design derives from the group"},
          m.projection);
  v.field({"projection_margin", "", "the box's widening beyond the failures' theta*, x |theta*|",
           fields::Range{0.0, 1.0, false, true}},
          m.projection_margin);
  v.field({"dead_zone_rad", "rad", "no adaptation while |epsilon| <= it", fields::non_negative()},
          m.dead_zone_rad);
  v.field({"sigma", "", "sigma-modification: leakage towards theta(0)", fields::non_negative()},
          m.sigma);
}

template <class V>
void visit_fields(V& v, RecorderConfig& r) {
  v.field({"rate_divider", "base steps", "records every Nth base step (fault events every step)",
           rate_divider_range()},
          r.rate_divider);
}

template <class V>
void visit_fields(V& v, GustSpec& g) {
  using fields::Field;
  v.field(Field{"amplitude_mps", "m/s", "V_m per axis, in `frame`", fields::in_range(-100, 100)}
              .must_be_given(),
          g.amplitude_mps);
  v.field({"length_m", "m", "d_m per axis: the gust follows the distance flown through the air",
           fields::Range{0.0, 1e6, true, false}},
          g.length_m);
  v.field(Field{"start_s", "s", "its start, within the run", fields::in_range(0, kMaxTime_s)}
              .must_be_given()
              .in_nanoseconds(),
          g.start_ns);
  v.field(Field{"frame", "", "body: rotates with the aircraft (the SFDI v_Bwind); ned"}.one_of(
              {"body", "ned"}),
          g.frame);
  v.field(Field{"shape", "", "ramp to V_m over d_m and hold (MIL-F-8785C), or back to 0 at 2 d_m"}
              .one_of({"ramp_hold", "full_cosine"}),
          g.shape);
}

/// Three exclusive forms; which one is given scenario_file.cpp checks after the read.
template <class V>
void visit_fields(V& v, DrydenSpec& d) {
  v.field({"intensity", "", "light, moderate, severe: W20 7.7, 15.4, 23.2 m/s (MIL-F-8785C)"},
          d.intensity);
  v.field({"wind_speed_20ft_mps", "m/s",
           "W20: sigma_w = 0.1 W20, intensities and scale lengths from the altitude",
           fields::in_range(0, 100)},
          d.wind_speed_20ft_mps);
  v.field({"sigma_mps", "m/s", "explicit sigma_u,v,w at every altitude, with scale_length_m",
           fields::in_range(0, 100)},
          d.sigma_mps);
  v.field({"scale_length_m", "m", "explicit L_u,v,w, with sigma_mps only",
           fields::Range{0.0, 1e6, true, false}},
          d.scale_length_m);
}

template <class V>
void visit_fields(V& v, WindConfig& w) {
  v.field({"constant_N_mps", "m/s", "mean wind, north east down", fields::in_range(-100, 100)},
          w.constant_N_mps);
  v.group({"dryden", "",
           "turbulence, exactly one of intensity, wind_speed_20ft_mps, sigma_mps; absent: none"},
          w.dryden);
  v.list({"gusts", "", "discrete 1-cosine gusts; each adds"}, w.gusts);
}

/// surface_index is not a key: the reader finds it in the aircraft.
template <class V>
void visit_fields(V& v, TestInputSpec& t) {
  using fields::Field;
  v.field(
      Field{"surface", "", "a surface of the aircraft (clones included)"}.a_name().must_be_given(),
      t.surface);
  v.field(Field{"amplitude_deg", "deg", "a (negative: the phase pi)", fields::in_range(-90, 90)}
              .scaled(kDegToRad)
              .must_be_given(),
          t.amplitude_rad);
  v.field(Field{"frequency_radps", "rad/s", "omega", fields::non_negative()}.must_be_given(),
          t.frequency_radps);
  v.field(
      Field{"start_s", "s", "nothing before it", fields::in_range(0, kMaxTime_s)}.in_nanoseconds(),
      t.start_ns);
}

}  // namespace fdisim::config
