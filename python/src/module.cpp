// feudalnav._feudalnav: the C++ core for Python. Graphs are loaded, checked and
// run by the same code as the `feudalnav` command (the framework's loader,
// validator and executor, every registered actor type); results come back as
// the dicts `feudalnav run` writes to results.jsonl. The GIL is released while
// episodes run.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "feudalnav/eval/run.hpp"
#include "feudalnav/framework/cdr.hpp"
#include "feudalnav/framework/executor.hpp"
#include "feudalnav/framework/graph.hpp"
#include "feudalnav/framework/graph_settings.hpp"
#include "feudalnav/framework/recorder.hpp"
#include "feudalnav/framework/yaml_reader.hpp"

namespace py = pybind11;

namespace {

/// A Python value as a graph parameter: True/False as true/false, a list or tuple as a list,
/// anything else as its text.
fn::ParamValue param_value(const std::string& key, const py::handle& value) {
  const fn::SourceLocation where = fn::SourceLocation::command_line("set " + key);
  const auto text = [](const py::handle& v) -> std::string {
    if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
    return py::str(v).cast<std::string>();
  };
  fn::ParamValue p;
  p.where = where;
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    p.is_list = true;
    for (const auto& item : value) p.list.push_back(text(item));
  } else {
    p.scalar = text(value);
  }
  return p;
}

/// `settings` ({"actor.param": value}) over the graph; a key that names no actor is a GraphError
/// at that key, as `--set` reports it.
void apply_settings(fn::GraphSpec& g, const py::dict& settings) {
  std::vector<fn::Diagnostic> problems;
  for (const auto& [k, v] : settings) {
    const std::string key = py::str(k).cast<std::string>();
    if (const std::string why = fn::set_actor_param(g, key, param_value(key, v)); !why.empty())
      problems.push_back({fn::SourceLocation::command_line("set " + key), why, "e.g. {\"worker.epsilon\": 0.2}"});
  }
  if (!problems.empty()) throw fn::GraphError(problems);
}

/// A graph loaded from its file, with `set` applied, and checked against the actor types.
struct Graph {
  fn::GraphSpec spec;

  static Graph load(const std::string& path, const py::object& set) {
    Graph g{fn::load_graph_file(path)};
    if (!set.is_none()) apply_settings(g.spec, set.cast<py::dict>());
    fn::validate_graph(g.spec);
    return g;
  }

  /// `ids`: the episode ids to run (default 0..episodes-1), each seeded from (seed, id) as always;
  /// `on_result(record)` is called as each episode completes, from the thread that ran it.
  py::list run(int episodes, std::uint64_t seed, int threads, int pipelines, bool digest, const py::object& ids,
               const py::object& on_result) const {
    std::vector<fn::EpisodeInfo> plan;
    if (ids.is_none()) {
      if (episodes < 1) throw py::value_error("episodes must be at least 1, got " + std::to_string(episodes));
      plan = fn::make_episodes(episodes, seed);
    } else {
      for (const auto& id : ids) plan.push_back(fn::make_episodes(1, seed, id.cast<std::uint64_t>()).front());
      if (plan.empty()) throw py::value_error("ids names no episode");
    }
    fn::ExecutorOptions o;
    o.threads = threads;
    o.pipelines = pipelines;
    o.digest = digest;
    o.run_settings = {{"seed", std::to_string(seed)}};
    const py::object loads = py::module_::import("json").attr("loads");
    std::function<void(const fn::EpisodeResult&)> each;
    std::string callback_error;  // a raising callback must not unwind through the executor
    if (!on_result.is_none())
      each = [&](const fn::EpisodeResult& r) {
        py::gil_scoped_acquire gil;
        try {
          on_result(loads(r.to_json()));
        } catch (py::error_already_set& e) {
          if (callback_error.empty()) callback_error = e.what();
        }
      };
    std::vector<fn::EpisodeResult> results;
    {
      py::gil_scoped_release free;
      fn::Executor ex(spec, o);
      results = ex.run(plan, each);
      if (!ex.aborted().empty()) throw std::runtime_error("the run stopped: " + ex.aborted());
    }
    if (!callback_error.empty()) throw std::runtime_error("on_result raised: " + callback_error);
    py::list out;
    for (const auto& r : results) out.append(loads(r.to_json()));
    return out;
  }
};

/// A recorded image as a NumPy array over the message's own pixels (height x width x channels,
/// uint8 or float32), which the array keeps alive; None for any other message.
py::object image_array(const fn::RecordedMessage& r) {
  int w = 0, h = 0, c = 0, encoding = 0;
  const std::uint8_t* data = nullptr;
  if (!r.type->as_image(r.message.get(), w, h, c, encoding, data) || !data) return py::none();
  auto* keep = new std::shared_ptr<const void>(r.message);
  const py::capsule owner(keep, [](void* p) { delete static_cast<std::shared_ptr<const void>*>(p); });
  const std::vector<py::ssize_t> shape = {h, w, c};
  if (encoding == 1) {
    py::array_t<float> a(shape, reinterpret_cast<const float*>(data), owner);
    a.attr("setflags")(py::arg("write") = false);  // a recording is read-only, and shared
    return std::move(a);
  }
  py::array_t<std::uint8_t> a(shape, data, owner);
  a.attr("setflags")(py::arg("write") = false);
  return std::move(a);
}

py::list diagnostics_of(const fn::GraphError& e) {
  py::list out;
  for (const auto& d : e.diagnostics()) out.append(d);
  return out;
}

}  // namespace

PYBIND11_MODULE(_feudalnav, m) {
  m.doc() = "FeudalNav's C++ core: graphs loaded, validated and run as the feudalnav command does";

  py::class_<fn::Diagnostic>(m, "Diagnostic", "one problem of a graph: where, what, and how to fix it")
      .def_property_readonly("file", [](const fn::Diagnostic& d) { return d.where.file; })
      .def_property_readonly("line", [](const fn::Diagnostic& d) { return d.where.line; })
      .def_property_readonly("column", [](const fn::Diagnostic& d) { return d.where.column; })
      .def_readonly("message", &fn::Diagnostic::message)
      .def_readonly("fix", &fn::Diagnostic::fix)
      .def("__str__", &fn::Diagnostic::str)
      .def("__repr__", [](const fn::Diagnostic& d) { return "<Diagnostic " + d.str() + ">"; });

  m.def(
      "_validate",
      [](const std::string& path, const py::object& set) {
        try {
          Graph::load(path, set);
        } catch (const fn::GraphError& e) {
          return diagnostics_of(e);
        }
        return py::list();
      },
      py::arg("path"), py::arg("set") = py::none());

  m.def(
      "_bench",
      [](const std::string& config, const std::string& shard, const std::string& out, int threads, int per_category,
         bool quiet) {
        fn::eval::BenchRunOptions o;
        o.config = config;
        o.shard = shard;
        o.out = out;
        o.threads = threads;
        o.per_category = per_category;
        o.quiet = quiet;
        fn::eval::BenchRun r;
        try {
          py::gil_scoped_release free;
          r = fn::eval::run_benchmark(o);
        } catch (const fn::GraphError& e) {
          throw py::value_error(e.what());
        }
        return py::make_tuple(r.status, r.out);
      },
      py::arg("config"), py::arg("shard") = "", py::arg("out") = "", py::arg("threads") = -1,
      py::arg("per_category") = 0, py::arg("quiet") = true);

  m.def(
      "_read_recording",
      [](const std::string& path) {
        std::vector<fn::RecordedMessage> messages;
        {
          py::gil_scoped_release free;
          messages = fn::read_recording(path);
        }
        py::list out;
        for (const auto& r : messages) {
          const fn_Stamp& st = fn::stamp_of(r.message.get());
          const std::vector<std::uint8_t> cdr = fn::to_cdr(*r.type, r.message.get());
          out.append(py::make_tuple(r.channel, st.episode, st.tick, r.type->name, r.type->summary(r.message.get()),
                                    image_array(r), py::bytes(reinterpret_cast<const char*>(cdr.data()), cdr.size())));
        }
        return out;
      },
      py::arg("path"));

  py::class_<Graph>(m, "_Graph")
      .def_static(
          "load",
          [](const std::string& path, const py::object& set) {
            try {
              return Graph::load(path, set);
            } catch (const fn::GraphError& e) {
              throw py::value_error(e.what());
            }
          },
          py::arg("path"), py::arg("set") = py::none())
      .def_property_readonly("name", [](const Graph& g) { return g.spec.name; })
      .def_property_readonly("file", [](const Graph& g) { return g.spec.file; })
      .def_property_readonly("mode", [](const Graph& g) { return g.spec.mode; })
      .def_property_readonly("max_ticks", [](const Graph& g) { return g.spec.max_ticks; })
      .def_property_readonly("actors",
                             [](const Graph& g) {
                               py::dict out;
                               for (const auto& a : g.spec.actors) out[py::str(a.name)] = a.type;
                               return out;
                             })
      .def("run", &Graph::run, py::arg("episodes") = 4, py::arg("seed") = 1, py::arg("threads") = 0,
           py::arg("pipelines") = 0, py::arg("digest") = false, py::arg("ids") = py::none(),
           py::arg("on_result") = py::none());
}
