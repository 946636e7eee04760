// Predictions (shipman.predict and the one-maneuver calls): what to run (Spec, in SI units
// and radians as PredictionSpec is), the options as the CLI sets them, and the results:
// the measures of every maneuver as dicts keyed as results.json keys them (units in the
// names: _m, _s, _deg, _kn; docs/results.md), and the time histories as NumPy arrays that
// view the Trajectory's samples without a copy, each holding the Prediction alive.

#include <cmath>
#include <cstddef>
#include <optional>
#include <type_traits>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "binding.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/results_json.hpp"
#include "shipman/model/validate.hpp"
#include "shipman/prediction.hpp"
#include "shipman/report/text_report.hpp"

namespace shipman::python {
namespace {

using Settings = std::vector<std::pair<std::string, std::string>>;
using PredictionPtr = std::shared_ptr<Prediction>;
using units::deg;

/// A number as results.json writes it: None when not finite, no -0.
py::object number(double v) {
  if (!std::isfinite(v)) return py::none();
  return py::float_(v == 0 ? 0.0 : v);
}
py::object number(const std::optional<double>& v, double scale = 1.0) { return v ? number(*v * scale) : py::none(); }
py::object degrees(const std::optional<double>& v) { return v ? number(deg(*v)) : py::none(); }
/// An angle given in degrees, as results.json writes it: 15, not 14.999999999999998.
py::object given_degrees(double radians) { return number(std::round(deg(radians) * 1e9) / 1e9); }
py::list numbers(const std::vector<double>& v, double scale = 1.0) {
  py::list a;
  for (double x : v) a.append(number(x * scale));
  return a;
}

/// The run's outcome ("status") and, when it has one, its message, as results.json's "run".
void add_run(py::dict& d, const RunResult& r) {
  d["status"] = std::string(outcome_name(r.outcome));
  d["message"] = r.message;
}

/// Read-only NumPy views of the double at byte `offset` of each of `samples` (stride
/// sizeof(S)), whose base keeps `owner` alive.
template <class S>
class Columns {
  static_assert(std::is_standard_layout_v<S> && sizeof(S) % alignof(double) == 0,
                "the columns are strided views of the samples' doubles");

 public:
  Columns(const PredictionPtr& owner, const std::vector<S>& samples)
      : samples_(samples),
        base_(new std::shared_ptr<const void>(owner),
              [](void* p) { delete static_cast<std::shared_ptr<const void>*>(p); }) {}
  py::array_t<double> operator()(std::size_t offset) const {
    if (samples_.empty()) return py::array_t<double>(0);
    const char* start = reinterpret_cast<const char*>(samples_.data());
    py::array_t<double> a({samples_.size()}, {sizeof(S)}, reinterpret_cast<const double*>(start + offset), base_);
    a.attr("setflags")(py::arg("write") = false);
    return a;
  }

 private:
  const std::vector<S>& samples_;
  py::capsule base_;
};

/// The samples of `trajectory` as columns [SI units, radians], each a read-only NumPy view
/// of the samples (stride sizeof(Sample)) whose base keeps `owner` alive.
py::dict history(const PredictionPtr& owner, const Trajectory& trajectory) {
  const Columns<Sample> column(owner, trajectory.samples());
  constexpr std::size_t x = offsetof(Sample, x);
  py::dict h;
  h["t_s"] = column(offsetof(Sample, t));
  h["u_m_s"] = column(x + offsetof(State, u));
  h["v_m_s"] = column(x + offsetof(State, v));
  h["r_rad_s"] = column(x + offsetof(State, r));
  h["psi_rad"] = column(x + offsetof(State, psi));
  h["x0_m"] = column(x + offsetof(State, x0));
  h["y0_m"] = column(x + offsetof(State, y0));
  h["rudder_rad"] = column(offsetof(Sample, rudder));
  h["rudder_rate_rad_s"] = column(offsetof(Sample, rudder_rate));
  return h;
}

py::dict turning_row(const TurningResult& t) {
  const TurningParameters& q = t.parameters;
  py::dict row;
  row["rudder_deg"] = given_degrees(q.rudder);
  row["advance_90_m"] = number(q.advance_90);
  row["transfer_90_m"] = number(q.transfer_90);
  row["max_advance_m"] = number(q.max_advance);
  row["tactical_diameter_m"] = number(q.tactical_diameter);
  row["time_90_s"] = number(q.time_90);
  row["time_180_s"] = number(q.time_180);
  row["max_transfer_m"] = number(q.max_transfer);
  row["steady_radius_m"] = number(q.steady_radius);
  row["steady_drift_deg"] = degrees(q.steady_drift);
  row["steady_speed_kn"] = number(q.steady_speed, 1.0 / units::kKnot);
  add_run(row, t.run.result);
  return row;
}

py::dict zigzag_dict(const ZigzagResult& z) {
  py::dict o;
  o["rudder_deg"] = given_degrees(z.run.spec.rudder);
  o["heading_deg"] = given_degrees(z.run.spec.heading);
  o["first_rudder_deg"] = given_degrees(z.run.spec.first_side * z.run.spec.rudder);
  o["overshoots_deg"] = numbers(z.measures.overshoots, 1.0 / units::kDegree);
  o["overshoot_times_s"] = numbers(z.measures.overshoot_times);
  o["execute_times_s"] = numbers(z.run.execute_times);
  o["reach_times_s"] = numbers(z.measures.reach_times);
  o["period_s"] = number(z.measures.period);
  add_run(o, z.run.result);
  return o;
}

py::list spiral_steps(const SpiralResult& spiral) {
  py::list steps;
  for (const SpiralPoint& s : spiral.points) {
    py::dict row;
    row["rudder_deg"] = given_degrees(s.rudder);
    row["steady_yaw_rate_deg_s"] = number(deg(s.steady_yaw_rate));
    row["time_to_steady_s"] = number(s.time_to_steady);
    row["speed_kn"] = number(s.speed / units::kKnot);
    row["drift_deg"] = number(deg(s.drift));
    row["radius_m"] = number(s.radius);
    row["steady"] = s.steady;
    steps.append(row);
  }
  return steps;
}

py::dict pull_out_dict(const PullOutResult& r) {
  py::dict o;
  o["rudder_deg"] = given_degrees(r.run.rudder);
  o["release_time_s"] = number(r.run.t_release);
  o["release_yaw_rate_deg_s"] = number(deg(r.measures.release_yaw_rate));
  o["residual_yaw_rate_deg_s"] = number(deg(r.measures.residual_yaw_rate));
  add_run(o, r.run.result);
  return o;
}

/// The crash stop's samples as columns [SI, radians], read-only NumPy views as history()
/// makes them; the engine phase as a list of names.
py::dict crash_stop_history(const PredictionPtr& owner, const CrashStopRun& run) {
  const auto& samples = run.samples;
  const Columns<CrashStopSample> column(owner, samples);
  constexpr std::size_t x = offsetof(CrashStopSample, x), f = offsetof(CrashStopSample, forces);
  auto state = [&](std::size_t i) { return column(x + i * sizeof(double)); };
  py::dict h;
  h["t_s"] = column(offsetof(CrashStopSample, t));
  h["u_m_s"] = state(kStopU);
  h["v_m_s"] = state(kStopV);
  h["r_rad_s"] = state(kStopR);
  h["psi_rad"] = state(kStopPsi);
  h["x0_m"] = state(kStopX0);
  h["y0_m"] = state(kStopY0);
  h["revolutions_rev_s"] = state(kStopN);
  h["track_m"] = state(kStopTrack);
  h["rudder_rad"] = column(offsetof(CrashStopSample, rudder));
  h["thrust_N"] = column(f + offsetof(StoppingForces, thrust));
  h["torque_N_m"] = column(f + offsetof(StoppingForces, torque));
  h["engine_torque_N_m"] = column(f + offsetof(StoppingForces, engine_torque));
  h["resistance_N"] = column(f + offsetof(StoppingForces, resistance));
  h["blend"] = column(f + offsetof(StoppingForces, blend));
  h["pitch_angle_rad"] = column(f + offsetof(StoppingForces, pitch_angle));
  py::list phases;
  for (const CrashStopSample& s : samples) phases.append(std::string(engine_phase_name(s.phase)));
  h["engine_phase"] = phases;
  return h;
}

py::list reverse_points(const ReverseSpiralRun& run) {
  py::list points;
  for (const ReversePoint& r : run.points) {
    py::dict o;
    o["commanded_yaw_rate_deg_s"] = number(std::round(deg(r.commanded_yaw_rate) * 1e9) / 1e9);
    o["mean_yaw_rate_deg_s"] = number(deg(r.mean_yaw_rate));
    o["mean_rudder_deg"] = number(deg(r.mean_rudder));
    o["speed_kn"] = number(r.speed / units::kKnot);
    o["time_s"] = number(r.time);
    o["steady"] = r.steady;
    o["rudder_limited"] = r.rudder_limited;
    points.append(o);
  }
  return points;
}

py::dict stability_dict(const Stability& s) {
  py::dict o;
  o["C"] = number(s.C);
  o["sigma1"] = number(s.sigma1);
  o["sigma2"] = number(s.sigma2);
  o["sigma3"] = number(s.sigma3);
  o["sigma12_imag"] = s.complex_roots ? number(s.sigma_imag) : py::none();
  o["r_delta_slope_deg_s_per_deg"] = number(s.r_delta_slope);
  o["neutral_rudder_deg"] = number(deg(s.neutral_rudder));
  o["stable"] = s.stable();
  return o;
}

bool is_option(const ShipSetting& s) { return s.key.compare(0, 8, "options.") == 0; }

/// The prediction as `shipman predict` makes it (apps/shipman/main.cpp run_predict): the
/// options from `classic`, the file's open-water interpolation, the ship's options.NAME
/// overrides, then the call's; each checked by the library; the file's warnings first.
PredictionPtr run_predict(const LoadedShip& ship, const PredictionSpec& spec, bool classic, const Settings& given) {
  const ShipFile& file = *ship.file;
  PredictionOptions options = classic ? classic_1965_options() : PredictionOptions{};
  if (file.interpolation) options.interpolation = *file.interpolation;
  std::vector<ShipSetting> from_ship;
  for (const ShipSetting& s : ship.settings)
    if (is_option(s)) from_ship.push_back(s);
  apply_option_settings(options, from_ship, kOverrideOption);
  std::vector<ShipSetting> from_call;
  for (const auto& [name, value] : given) from_call.push_back({"options." + name, value});
  apply_option_settings(options, from_call, "predict()");
  if (std::vector<InputProblem> problems = validate(options); !problems.empty()) throw InputError(problems);
  if (std::vector<InputProblem> problems = validate(spec, file.ship); !problems.empty()) throw InputError(problems);
  auto p = std::make_shared<Prediction>([&] {
    try {
      return predict(file.ship, spec, options, ship.path, file.key_lines);
    } catch (const InputError& e) {
      throw with_lines(e, file);
    }
  }());
  p->provenance.input_sha256 = file.sha256;
  for (auto& w : p->warnings)  // a warning about an overridden value names the override
    for (const auto& [key, option] : file.set_keys)
      if (const std::string at = ship.path + ": " + key + ": "; w.compare(0, at.size(), at) == 0)
        w = option + ": " + w.substr(ship.path.size() + 2);
  p->warnings.insert(p->warnings.begin(), file.warnings.begin(), file.warnings.end());
  return p;
}

}  // namespace

void bind_prediction(py::module_& m) {
  py::class_<ZigzagSpec>(m, "ZigzagSpec", "A zig-zag: rudder and heading [rad], first side (+1 port, -1 starboard), duration [s]")
      .def(py::init<>())
      .def_readwrite("rudder", &ZigzagSpec::rudder)
      .def_readwrite("heading", &ZigzagSpec::heading)
      .def_readwrite("first_side", &ZigzagSpec::first_side)
      .def_readwrite("duration", &ZigzagSpec::duration);
  py::class_<SpiralSpec>(m, "SpiralSpec", "A spiral: DSM1..DSM4 and DSMD1..DSMD3 [rad], max_step_time [s] or None")
      .def(py::init<>())
      .def_readwrite("dsm", &SpiralSpec::dsm)
      .def_readwrite("dsmd", &SpiralSpec::dsmd)
      .def_readwrite("max_step_time", &SpiralSpec::max_step_time);
  py::class_<ReverseSpiralSpec>(m, "ReverseSpiralSpec", "A reverse spiral: commanded yaw rates [rad/s]")
      .def(py::init<>())
      .def_readwrite("yaw_rates", &ReverseSpiralSpec::yaw_rates);
  py::class_<PredictionSpec>(m, "Spec", "What to predict (PredictionSpec): angles [rad], times [s]; empty runs nothing")
      .def(py::init<>())
      .def(py::init<const PredictionSpec&>())
      .def_readwrite("turning_parameter_rudders", &PredictionSpec::turning_parameter_rudders)
      .def_readwrite("turning_circle_rudders", &PredictionSpec::turning_circle_rudders)
      .def_readwrite("turning_heading_change", &PredictionSpec::turning_heading_change)
      .def_readwrite("turning_time_limit", &PredictionSpec::turning_time_limit)
      .def_readwrite("zigzags", &PredictionSpec::zigzags)
      .def_readwrite("spiral", &PredictionSpec::spiral)
      .def_readwrite("imo", &PredictionSpec::imo)
      .def_readwrite("pull_out_rudders", &PredictionSpec::pull_out_rudders)
      .def_readwrite("pull_out_turn_time", &PredictionSpec::pull_out_turn_time)
      .def_readwrite("pull_out_decay_time", &PredictionSpec::pull_out_decay_time)
      .def_readwrite("reverse_spiral", &PredictionSpec::reverse_spiral)
      .def_readwrite("crash_stop", &PredictionSpec::crash_stop);
  m.def("standard_1965_spec", &standard_1965_spec, "The standard set (PredictionSpec standard_1965_spec())");
  m.def("ship_maneuvers", [](const LoadedShip& s) { return s.file->maneuvers; },
        "The ship file's [maneuvers], or the standard set when it has none");

  py::class_<Prediction, PredictionPtr>(m, "Prediction", "A prediction's results (shipman::Prediction)")
      .def_property_readonly("title", [](const Prediction& p) { return p.ship.title; })
      .def_property_readonly("warnings", [](const Prediction& p) { return p.warnings; })
      .def_property_readonly("initial_rudder_deg", [](const Prediction& p) { return deg(p.initial_rudder); })
      .def_property_readonly("length_m", [](const Prediction& p) { return p.ship.particulars.length_between_perpendiculars; })
      .def_property_readonly("beam_m", [](const Prediction& p) { return p.ship.particulars.beam; })
      .def_property_readonly("approach_speed_m_s", [](const Prediction& p) { return p.ship.approach_speed; })
      .def_property_readonly("imperial", [](const Prediction& p) { return p.ship.display.imperial; })
      .def_property_readonly("shipman_version", [](const Prediction& p) { return p.provenance.shipman_version; })
      .def("stability", [](const Prediction& p) { return stability_dict(p.stability); })
      .def("turning_parameters",
           [](const Prediction& p) {
             py::list rows;
             for (const TurningResult& t : p.turning_parameters) rows.append(turning_row(t));
             return rows;
           })
      .def("turning_circles",
           [](const PredictionPtr& p) {
             py::list out;
             for (const TurningResult& t : p->turning_circles) {
               py::dict d = turning_row(t);
               d["history"] = history(p, t.run.trajectory);
               out.append(d);
             }
             return out;
           })
      .def("zigzags",
           [](const PredictionPtr& p) {
             py::list out;
             for (const ZigzagResult& z : p->zigzags) {
               py::dict d = zigzag_dict(z);
               d["history"] = history(p, z.run.trajectory);
               out.append(d);
             }
             return out;
           })
      .def("spiral",
           [](const PredictionPtr& p) -> py::object {
             if (!p->spiral) return py::none();
             py::dict d;
             d["steps"] = spiral_steps(*p->spiral);
             add_run(d, p->spiral->run.result);
             d["history"] = history(p, p->spiral->run.trajectory);
             return d;
           })
      .def("pull_outs",
           [](const PredictionPtr& p) {
             py::list out;
             for (const PullOutResult& r : p->pull_outs) {
               py::dict d = pull_out_dict(r);
               d["history"] = history(p, r.run.trajectory);
               out.append(d);
             }
             return out;
           })
      .def("reverse_spiral",
           [](const PredictionPtr& p) -> py::object {
             if (!p->reverse_spiral) return py::none();
             py::dict d;
             d["points"] = reverse_points(*p->reverse_spiral);
             add_run(d, p->reverse_spiral->result);
             d["history"] = history(p, p->reverse_spiral->trajectory);
             return d;
           })
      .def("crash_stop",
           [](const PredictionPtr& p) -> py::object {
             if (!p->crash_stop || !p->ship.stopping) return py::none();
             py::dict d;
             d["measures"] = py::str(crash_stop_measures_json(*p->crash_stop, *p->ship.stopping,
                                                              p->ship.particulars.length_between_perpendiculars)
                                         .dump());
             d["history"] = crash_stop_history(p, *p->crash_stop);
             return d;
           },
           "None, or {\"measures\": results.json's crash_stop without its history (JSON text), \"history\": columns}")
      .def("imo_json",
           [](const Prediction& p) -> py::object {
             if (!p.imo) return py::none();
             return py::str(imo_json(*p.imo).dump());
           })
      .def("imo_table",
           [](const Prediction& p) -> py::object {
             if (!p.imo) return py::none();
             return py::str(imo_table(*p.imo, p.ship.display.imperial));
           })
      .def("results_json", [](const Prediction& p) { return results_json(p).dump(); },
           "results.json of the prediction, as `shipman predict --json` prints it (text)")
      .def("text_report", [](const Prediction& p) { return text_report(p); }, "report.txt");

  m.def("predict", &run_predict, py::arg("ship"), py::arg("spec"), py::arg("classic") = false,
        py::arg("options") = Settings{}, py::call_guard<py::gil_scoped_release>(),
        "Runs `spec` on `ship` with the CLI's options (classic, then [(NAME, TOML value)] of a study's [options])");
}

}  // namespace shipman::python
