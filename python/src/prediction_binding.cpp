// Predictions (shipman.predict and the one-maneuver calls): what to run (Spec, in SI units
// and radians as PredictionSpec is), the options as the CLI sets them, and the results:
// the measures of every maneuver as results.json's own objects (shipman/io/results_json.hpp),
// as JSON text that python/shipman/_results.py reads (units in the names: _m, _s, _deg,
// _kn; docs/results.md), and the time histories as NumPy arrays that view the
// Trajectory's samples without a copy, each holding the Prediction alive.

#include <cmath>
#include <cstddef>
#include <optional>
#include <type_traits>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "binding.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/results_json.hpp"
#include "shipman/pipeline.hpp"
#include "shipman/prediction.hpp"
#include "shipman/report/text_report.hpp"

namespace shipman::python {
namespace {

using Settings = std::vector<std::pair<std::string, std::string>>;
using PredictionPtr = std::shared_ptr<Prediction>;
using units::deg;

/// A run's object as results.json has it (shipman/io/results_json.hpp), as JSON text: the
/// package reads it (python/shipman/_results.py), so that no key is restated here.
py::str json_text(const nlohmann::ordered_json& j) { return py::str(j.dump()); }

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

/// A read-only NumPy view of column `c` of `values`, `width` doubles a row (a trajectory's
/// further columns), whose base keeps `owner` alive.
py::array_t<double> strided_view(const PredictionPtr& owner, const std::vector<double>& values, std::size_t c,
                                 std::size_t width) {
  const std::size_t rows = width ? values.size() / width : 0;
  if (rows == 0) return py::array_t<double>(0);
  py::capsule base(new std::shared_ptr<const void>(owner),
                   [](void* p) { delete static_cast<std::shared_ptr<const void>*>(p); });
  py::array_t<double> a({rows}, {width * sizeof(double)}, values.data() + c, base);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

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

/// {"measures": JSON text, "history": columns}: a run of `trajectory`, as the package's
/// result objects take it.
py::dict run_dict(const nlohmann::ordered_json& measures, const PredictionPtr& owner, const Trajectory& trajectory) {
  py::dict d;
  d["measures"] = json_text(measures);
  d["history"] = history(owner, trajectory);
  return d;
}

/// The crash stop's trajectory as columns [SI, radians]: the six states and the rudder as
/// history() makes them, then each further column of the trajectory (revolutions, track,
/// forces) by its name, all read-only NumPy views; the engine phase as a list of names.
py::dict crash_stop_history(const PredictionPtr& owner, const CrashStopRun& run) {
  const Trajectory& tr = run.trajectory;
  py::dict h = history(owner, tr);
  const std::size_t width = tr.columns().size();
  for (std::size_t c = 0; c < width; ++c) {
    if (c == kColumnEnginePhase) continue;
    h[py::str(std::string(tr.columns()[c].key))] = strided_view(owner, tr.column_values(), c, width);
  }
  py::list phases;
  for (std::size_t i = 0; i < tr.size(); ++i) phases.append(std::string(engine_phase_name(engine_phase_at(tr, i))));
  h["engine_phase"] = phases;
  return h;
}

bool is_option(const ShipSetting& s) { return s.key.compare(0, 8, "options.") == 0; }

/// The prediction as `shipman predict` makes it (run_prediction, shipman/pipeline.hpp) of
/// the ship as loaded: the options from `classic`, the file's open-water interpolation,
/// the ship's options.NAME overrides, then the call's; each checked by the library; the
/// file's warnings first.
PredictionPtr run_predict(const LoadedShip& ship, const PredictionSpec& spec, bool classic, const Settings& given) {
  PredictionRequest request;
  request.ship_file = ship.path;
  request.file = ship.file;
  for (const ShipSetting& s : ship.settings)
    if (is_option(s)) request.settings.push_back(s);
  request.settings_option = kOverrideOption;
  for (const auto& [name, value] : given) request.more_options.settings.push_back({"options." + name, value});
  request.more_options.option = "predict()";
  request.options = classic ? classic_1965_options() : PredictionOptions{};
  request.spec = spec;
  return std::make_shared<Prediction>(run_prediction(request));
}

/// What to predict: the spec and its parts (PredictionSpec), the standard set and a ship's.
void bind_spec(py::module_& m) {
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
}

/// The maneuvers' results of a Prediction: each run's measures (results.json's object, JSON
/// text) and its history (NumPy views).
void bind_maneuver_results(py::class_<Prediction, PredictionPtr>& prediction) {
  prediction
      .def("turning_parameters",
           [](const Prediction& p) {
             py::list rows;
             for (const TurningResult& t : p.turning_parameters) {
               py::dict d;
               d["measures"] = json_text(turning_parameters_json(t));
               rows.append(d);
             }
             return rows;
           },
           "[{\"measures\": a row of results.json's turning_parameters (JSON text)}]")
      .def("turning_circles",
           [](const PredictionPtr& p) {
             py::list out;
             for (const TurningResult& t : p->turning_circles)
               out.append(run_dict(turning_parameters_json(t), p, t.run.trajectory));
             return out;
           },
           "[{\"measures\": the turn's row as in turning_parameters (JSON text), \"history\": columns}]")
      .def("zigzags",
           [](const PredictionPtr& p) {
             py::list out;
             for (const ZigzagResult& z : p->zigzags) out.append(run_dict(zigzag_json(z), p, z.run.trajectory));
             return out;
           },
           "[{\"measures\": results.json's zig-zag without its history (JSON text), \"history\": columns}]")
      .def("spiral",
           [](const PredictionPtr& p) -> py::object {
             if (!p->spiral) return py::none();
             return run_dict(spiral_json(*p->spiral), p, p->spiral->run.trajectory);
           },
           "None, or {\"measures\": results.json's spiral (JSON text), \"history\": columns}")
      .def("pull_outs",
           [](const PredictionPtr& p) {
             py::list out;
             for (const PullOutResult& r : p->pull_outs) out.append(run_dict(pull_out_json(r), p, r.run.trajectory));
             return out;
           },
           "[{\"measures\": results.json's pull-out without its history (JSON text), \"history\": columns}]")
      .def("reverse_spiral",
           [](const PredictionPtr& p) -> py::object {
             if (!p->reverse_spiral) return py::none();
             return run_dict(reverse_spiral_json(*p->reverse_spiral), p, p->reverse_spiral->trajectory);
           },
           "None, or {\"measures\": results.json's reverse_spiral (JSON text), \"history\": columns}");
}

}  // namespace

void bind_prediction(py::module_& m) {
  bind_spec(m);
  py::class_<Prediction, PredictionPtr> prediction(m, "Prediction", "A prediction's results (shipman::Prediction)");
  bind_maneuver_results(prediction);
  prediction
      .def_property_readonly("title", [](const Prediction& p) { return p.ship.title; })
      .def_property_readonly("warnings", [](const Prediction& p) { return p.warnings; })
      .def_property_readonly("initial_rudder_deg", [](const Prediction& p) { return deg(p.initial_rudder); })
      .def_property_readonly("length_m", [](const Prediction& p) { return p.ship.particulars.length_between_perpendiculars; })
      .def_property_readonly("beam_m", [](const Prediction& p) { return p.ship.particulars.beam; })
      .def_property_readonly("approach_speed_m_s", [](const Prediction& p) { return p.ship.approach_speed; })
      .def_property_readonly("imperial", [](const Prediction& p) { return p.ship.display.imperial; })
      .def_property_readonly("shipman_version", [](const Prediction& p) { return p.provenance.shipman_version; })
      .def("stability", [](const Prediction& p) { return json_text(stability_json(p.stability)); },
           "results.json's stability (JSON text)")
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
