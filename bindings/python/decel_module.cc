// _decel: the C++ half of the Python package (docs/python.md). Thin: load and validate a deck,
// run it into memory, hand back the history as one numpy array that owns its buffer.
//
// Ownership: a Deck holds a shared_ptr<const CompiledDeck> (which holds the shared_ptr<const
// sim::Model>); every RunOutput holds that same pointer, so the model outlives every Python
// object that refers to it whatever order Python's garbage collector frees them in. The Model is
// immutable and thread-safe, so runs may proceed from several Python threads at once: the GIL is
// released while sim::Run and MakeSummary execute.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "decel/core/diagnostics.h"
#include "decel/coupling/coupling.h"
#include "decel/io/deck.h"
#include "decel/io/outputs.h"
#include "decel/sim/memory_history.h"
#include "decel/sim/run.h"
#include "decel/special/dynamic_response.h"
#include "run_many.h"

namespace py = pybind11;

namespace {

using DeckPtr = std::shared_ptr<const decel::io::CompiledDeck>;

/// One diagnostic as a Python dict {file, line, column, path, message, text}.
py::dict DiagnosticToDict(const decel::Diagnostic& d) {
  py::dict o;
  o["file"] = d.file;
  o["line"] = d.line;
  o["column"] = d.column;
  o["path"] = d.path;
  o["message"] = d.message;
  o["text"] = d.Format();
  return o;
}

/// A compiled deck (or the list of diagnostics that stopped it).
struct CompileOutcome {
  DeckPtr deck;  // null when diagnostics is not empty
  std::vector<decel::Diagnostic> diagnostics;
};

template <typename F>
CompileOutcome Compile(F&& load) {
  CompileOutcome out;
  try {
    out.deck = std::make_shared<const decel::io::CompiledDeck>(load());
  } catch (const decel::InputError& e) {
    out.diagnostics = e.diagnostics().items();
  }
  return out;
}

/// A compiled deck as Python sees it.
struct Deck {
  DeckPtr deck;
};

/// (Deck or None, [diagnostic dicts]).
py::tuple ToPython(const CompileOutcome& c) {
  py::list diags;
  for (const auto& d : c.diagnostics) diags.append(DiagnosticToDict(d));
  return py::make_tuple(c.deck ? py::cast(Deck{c.deck}) : py::none(), diags);
}

/// The result of one run; keeps the deck (and so the model) alive.
struct RunOutput {
  DeckPtr deck;
  decel::sim::RunResult result;
  std::vector<std::string> columns;
  std::vector<double> data;  // row-major, rows x columns
  std::string summary_json;
};

std::shared_ptr<RunOutput> RunDeck(const DeckPtr& deck) {
  auto out = std::make_shared<RunOutput>();
  out->deck = deck;
  {
    py::gil_scoped_release release;
    decel::sim::MemoryHistory history;
    out->result = decel::sim::Run(*deck->model, &history);
    out->columns = history.columns();
    out->data = history.TakeData();
    out->summary_json = decel::io::MakeSummary(*deck, out->result).dump();
  }
  return out;
}

/// The history as a read-only (rows, columns) float64 array. The buffer is moved into a heap
/// vector owned by a capsule, so the array stays valid after the RunOutput is gone.
py::array HistoryArray(RunOutput& r) {
  const size_t ncol = r.columns.size();
  const size_t nrow = ncol ? r.data.size() / ncol : 0;
  auto* buf = new std::vector<double>(std::move(r.data));
  r.data.clear();
  py::capsule owner(buf, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  const auto row_stride = static_cast<py::ssize_t>(ncol * sizeof(double));
  py::array_t<double> a({static_cast<py::ssize_t>(nrow), static_cast<py::ssize_t>(ncol)},
                        {row_stride, static_cast<py::ssize_t>(sizeof(double))}, buf->data(), owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

/// A numpy float64 array of shape `shape` copied from `v`.
py::array_t<double> ToArray(const std::vector<double>& v, std::vector<py::ssize_t> shape) {
  py::array_t<double> a(shape);
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

/// decel.run_many's engine half (run_many.h): `values` per name, one value per case (a number,
/// a text, or None for the deck's value). Checks with the GIL held, runs without it.
py::dict RunMany(const Deck& d, const std::vector<std::string>& names, const py::list& values,
                 size_t cases, const std::string& metrics_json,
                 const std::vector<std::string>& history, uint64_t decimate, bool final_state,
                 int threads) {
  decel::python::ManyRequest q;
  q.names = names;
  q.cases = cases;
  q.metrics_json = metrics_json;
  q.history = history;
  q.decimate = decimate;
  q.final_state = final_state;
  q.threads = threads;
  for (const auto& list : values) {
    std::vector<decel::python::CaseValue> v;
    for (const auto& x : py::reinterpret_borrow<py::sequence>(list)) {
      if (x.is_none()) {
        v.emplace_back(std::numeric_limits<double>::quiet_NaN());
      } else if (py::isinstance<py::str>(x)) {
        v.emplace_back(x.cast<std::string>());
      } else {
        try {
          v.emplace_back(py::float_(x).cast<double>());
        } catch (const py::error_already_set&) {
          throw py::value_error(
              "run_many: '" + names.at(q.values.size()) +
              "': a value is neither a number nor a text: " + py::repr(x).cast<std::string>());
        }
      }
    }
    q.values.push_back(std::move(v));
  }
  const decel::python::ManyPlan plan = decel::python::Prepare(*d.deck, q);
  decel::python::ManyResult r;
  {
    py::gil_scoped_release release;
    r = decel::python::Execute(plan);
  }
  const auto n = static_cast<py::ssize_t>(r.cases);
  py::dict out;
  out["status"] = r.status;
  out["reason"] = r.reason;
  out["final_time"] = ToArray(r.final_time, {n});
  out["steps"] = ToArray(r.steps, {n});
  py::dict metrics;
  for (size_t i = 0; i < r.metric_names.size(); ++i) {
    metrics[py::str(r.metric_names[i])] = ToArray(r.metrics[i], {n});
  }
  out["metrics"] = metrics;
  out["final_state"] =
      final_state ? py::object(ToArray(r.final_state, {n, static_cast<py::ssize_t>(r.state_size)}))
                  : py::object(py::none());
  out["history_columns"] = r.history_columns;
  py::list h;
  const auto ncol = static_cast<py::ssize_t>(r.history_columns.size());
  for (const auto& rows : r.history) {
    h.append(ToArray(rows, {ncol ? static_cast<py::ssize_t>(rows.size()) / ncol : 0, ncol}));
  }
  out["history"] = h;
  out["binding"] = r.binding;
  return out;
}

}  // namespace

PYBIND11_MODULE(_decel, m) {
  m.doc() = "Decel engine bindings (use the `decel` package, not this module directly)";
  m.attr("__version__") = DECEL_VERSION;

  py::class_<RunOutput, std::shared_ptr<RunOutput>>(m, "RunOutput")
      .def_property_readonly(
          "status", [](const RunOutput& r) { return decel::sim::ToString(r.result.status); })
      .def_property_readonly("reason", [](const RunOutput& r) { return r.result.reason; })
      .def_property_readonly("final_time", [](const RunOutput& r) { return r.result.time; })
      .def_property_readonly("columns", [](const RunOutput& r) { return r.columns; })
      .def_property_readonly("summary_json", [](const RunOutput& r) { return r.summary_json; })
      .def_property_readonly("events",
                             [](const RunOutput& r) {
                               py::list l;
                               for (const auto& e : r.result.events) {
                                 l.append(py::make_tuple(e.name, e.time, e.trigger, e.actions));
                               }
                               return l;
                             })
      .def("take_history", &HistoryArray,
           "Moves the history out as a read-only (rows, columns) array (once).");

  py::class_<Deck>(m, "Deck")
      .def_property_readonly("name", [](const Deck& d) { return d.deck->model->name; })
      .def_property_readonly("path", [](const Deck& d) { return d.deck->path; })
      .def_property_readonly("end_time", [](const Deck& d) { return d.deck->model->end_time; })
      .def_property_readonly("bodies",
                             [](const Deck& d) {
                               std::vector<std::string> names;
                               for (const auto& b : d.deck->model->system.bodies()) {
                                 names.push_back(b.name);
                               }
                               return names;
                             })
      .def_property_readonly("event_names",
                             [](const Deck& d) {
                               std::vector<std::string> names;
                               for (const auto& e : d.deck->model->events) names.push_back(e.name);
                               return names;
                             })
      .def("resolved_json",
           [](const Deck& d) { return decel::io::DeckToJson(d.deck->tree).dump(); })
      .def(
          "run", [](const Deck& d) { return RunDeck(d.deck); },
          "Runs the deck (GIL released) and returns a RunOutput.")
      .def("run_many", &RunMany, py::arg("names"), py::arg("values"), py::arg("cases"),
           py::arg("metrics_json"), py::arg("history"), py::arg("decimate"), py::arg("final_state"),
           py::arg("threads"),
           "Runs many cases with per-case input values on threads (GIL released).");

  // Exposure models (docs/crew_escape.md): the DRI of an acceleration history.
  m.def(
      "dri",
      [](const std::vector<double>& t, const std::vector<double>& a, bool steady_start) {
        using decel::special::ResponseStart;
        decel::special::ResponseHistory r;
        try {
          r = decel::special::DynamicResponse(
              decel::special::kDriModel, t, a,
              steady_start ? ResponseStart::kSteady : ResponseStart::kRest);
        } catch (const std::invalid_argument& e) {
          throw py::value_error(e.what());
        }
        py::array_t<double> dr(static_cast<py::ssize_t>(r.dr.size()), r.dr.data());
        return py::make_tuple(dr, r.peak, r.peak_time);
      },
      py::arg("t"), py::arg("a"), py::arg("steady_start") = false);
  m.def(
      "brinkley",
      [](const std::vector<double>& t, const std::vector<double>& ax, const std::vector<double>& ay,
         const std::vector<double>& az, const std::string& level, bool steady_start) {
        using decel::special::RiskLevel;
        RiskLevel l = RiskLevel::kLow;
        if (level == "moderate") {
          l = RiskLevel::kModerate;
        } else if (level == "high") {
          l = RiskLevel::kHigh;
        } else if (level != "low") {
          throw py::value_error("level must be low, moderate or high, got '" + level + "'");
        }
        decel::special::BrinkleyHistory b;
        try {
          b = decel::special::BrinkleyResponse(t, ax, ay, az, l,
                                               steady_start ? decel::special::ResponseStart::kSteady
                                                            : decel::special::ResponseStart::kRest);
        } catch (const std::invalid_argument& e) {
          throw py::value_error(e.what());
        }
        py::list axes;
        for (const auto& h : b.axis) {
          py::array_t<double> dr(static_cast<py::ssize_t>(h.dr.size()), h.dr.data());
          axes.append(py::make_tuple(dr, h.peak, h.peak_time, h.trough, h.trough_time));
        }
        py::array_t<double> beta(static_cast<py::ssize_t>(b.beta.size()), b.beta.data());
        return py::make_tuple(axes, beta, b.beta_peak, b.beta_peak_time);
      },
      py::arg("t"), py::arg("ax"), py::arg("ay"), py::arg("az"), py::arg("level") = "low",
      py::arg("steady_start") = false);

  // Decel inside another simulation (docs/coupling.md): the stepping interface, numpy in and
  // out. The pure-Python decel.Coupling wraps it.
  using decel::coupling::Coupling;
  auto vec3 = [](const py::array_t<double, py::array::c_style | py::array::forcecast>& a,
                 const char* what) {
    if (a.size() != 3) throw py::value_error(std::string(what) + " must have 3 components");
    return decel::Vec3(a.at(0), a.at(1), a.at(2));
  };
  auto arr3 = [](const decel::Vec3& v) {
    py::array_t<double> a(3);
    for (py::ssize_t k = 0; k < 3; ++k) a.mutable_at(k) = v[static_cast<int>(k)];
    return a;
  };
  auto loads = [arr3](const decel::coupling::Loads& l) {
    return py::make_tuple(arr3(l.force_H), arr3(l.force_B), arr3(l.moment_B));
  };
  using Arr = py::array_t<double, py::array::c_style | py::array::forcecast>;
  py::class_<Coupling>(m, "Coupling")
      .def(
          "step",
          [vec3](Coupling& c, double t, const Arr& p, const Arr& v, const Arr& q, const Arr& w,
                 double dt, const Arr& a, const Arr& alpha, const py::object& air) {
            decel::coupling::VehicleState s;
            s.t = t;
            s.p_H = vec3(p, "position");
            s.v_H = vec3(v, "velocity");
            if (q.size() != 4) throw py::value_error("attitude must be a quaternion [w, x, y, z]");
            s.q_HB = decel::Quat(q.at(0), q.at(1), q.at(2), q.at(3));
            s.w_B = vec3(w, "rates");
            s.a_H = vec3(a, "acceleration");
            s.alpha_B = vec3(alpha, "angular_acceleration");
            decel::coupling::AirData ad;
            const bool given = !air.is_none();
            if (given) {
              const Arr x = air.cast<Arr>();
              if (x.size() != 7) throw py::value_error("air data: 7 numbers");
              ad = {x.at(0), x.at(1), x.at(2), x.at(3), decel::Vec3(x.at(4), x.at(5), x.at(6))};
            }
            std::string why;
            {
              py::gil_scoped_release release;
              why = c.Step(s, dt, given ? &ad : nullptr);
            }
            if (c.status() == decel::coupling::Status::kFailed) throw std::runtime_error(why);
            if (!why.empty() && c.status() == decel::coupling::Status::kRunning) {
              throw py::value_error(why);
            }
            return c.status() == decel::coupling::Status::kRunning;
          },
          py::arg("t"), py::arg("position"), py::arg("velocity"), py::arg("attitude"),
          py::arg("rates"), py::arg("dt"), py::arg("acceleration"), py::arg("angular_acceleration"),
          py::arg("air"))
      .def("mean_loads", [loads](const Coupling& c) { return loads(c.mean_loads()); })
      .def("end_loads", [loads](const Coupling& c) { return loads(c.end_loads()); })
      .def("command",
           [](Coupling& c, const std::string& element, const std::string& verb, int arg) {
             const std::string why = c.Command(element, verb, arg);
             if (!why.empty()) throw py::value_error(why);
           })
      .def_property_readonly("time", &Coupling::time)
      .def_property_readonly("status",
                             [](const Coupling& c) {
                               switch (c.status()) {
                                 case decel::coupling::Status::kRunning:
                                   return "running";
                                 case decel::coupling::Status::kTerminated:
                                   return "terminated";
                                 case decel::coupling::Status::kFailed:
                                   return "failed";
                               }
                               return "failed";
                             })
      .def_property_readonly("reason", &Coupling::status_reason)
      .def_property_readonly("columns", &Coupling::columns)
      .def_property_readonly("fired", &Coupling::fired)
      .def("outputs", [](Coupling& c) {
        const auto& row = c.Outputs();
        return py::array_t<double>(static_cast<py::ssize_t>(row.size()), row.data());
      });
  m.def("coupling_text",
        [](const std::string& text, const std::string& name, const std::string& base_dir) {
          std::unique_ptr<Coupling> c;
          std::vector<decel::Diagnostic> diagnostics;
          try {
            c = Coupling::FromText(text, name, base_dir);
          } catch (const decel::InputError& e) {
            diagnostics = e.diagnostics().items();
          }
          py::list ds;
          for (const auto& d : diagnostics) ds.append(DiagnosticToDict(d));
          return py::make_tuple(c ? py::cast(std::move(c)) : py::none(), ds);
        });
  m.def("coupling_file", [](const std::string& path) {
    std::unique_ptr<Coupling> c;
    std::vector<decel::Diagnostic> diagnostics;
    try {
      c = Coupling::FromFile(path);
    } catch (const decel::InputError& e) {
      diagnostics = e.diagnostics().items();
    }
    py::list ds;
    for (const auto& d : diagnostics) ds.append(DiagnosticToDict(d));
    return py::make_tuple(c ? py::cast(std::move(c)) : py::none(), ds);
  });

  m.def("compile_file", [](const std::string& path) {
    return ToPython(Compile([&] { return decel::io::LoadDeck(path); }));
  });
  m.def("compile_text", [](const std::string& text, const std::string& name,
                           const std::string& base_dir) {
    return ToPython(Compile([&] { return decel::io::LoadDeckFromText(text, name, base_dir); }));
  });
}
