// Actors written in Python: the `python:module.Class` family of actor types.
//
// A graph names `type: python:my_module.MyActor`; on first use the module is
// imported (from beside the graph file, then PYTHONPATH) and the class's
// declarations (feudalnav.actor: Input, Output, Param, `agent`) become the
// ports and parameters of a C++ actor, so that the validator checks its
// wiring, types, parameters and privileges as for any actor, at the graph's
// file:line. Each pipeline's actor holds one instance of the class.
//
// Messages cross as follows: an input image is a read-only NumPy array over
// the message's own pixels (no copy; the array keeps the message alive), any
// other message travels as XCDR2 bytes that feudalnav.actor decodes into a
// typed object with the IDL's field names; a write is encoded the same way
// and passes the type's validator before any reader sees it.
//
// The GIL is taken only around Python code; the feudalnav command starts an
// interpreter the first time a graph names a Python actor and never stops it
// (a Python caller's own interpreter is used as it is).
#include <pybind11/embed.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "feudalnav/framework/cdr.hpp"
#include "feudalnav/framework/idl_schema.hpp"
#include "feudalnav/framework/messages.hpp"
#include "feudalnav/framework/registry.hpp"

namespace py = pybind11;

namespace fn::python {
namespace {

/// Starts an interpreter when this process has none (the feudalnav command), once.
void ensure_interpreter() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (Py_IsInitialized()) return;  // inside Python: the caller's interpreter
    py::initialize_interpreter(false);  // Ctrl-C stays the command's
    {
      // The feudalnav package of this build (build/python/), before any installed one.
      std::error_code ec;
      const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
      const auto here = exe.parent_path().parent_path() / "python";
      if (!ec && std::filesystem::exists(here / "feudalnav" / "actor.py"))
        py::module_::import("sys").attr("path").attr("insert")(0, here.string());
    }
    PyEval_SaveThread();  // the pipelines take the GIL when they call Python; never given back
  });
}

/// The Python exception being handled, as Python prints it (with its traceback).
std::string python_error(const py::error_already_set& e) {
  try {
    const py::object lines = py::module_::import("traceback").attr("format_exception")(e.type(), e.value(), e.trace());
    return py::str("").attr("join")(lines).cast<std::string>();
  } catch (...) {
    return e.what();
  }
}

/// The Python exception being handled, on one line: what it says and where it was raised (for
/// a diagnostic, which is one line).
std::string python_error_line(const py::error_already_set& e) {
  try {
    const py::module_ tb = py::module_::import("traceback");
    std::string what = py::str("").attr("join")(tb.attr("format_exception_only")(e.type(), e.value())).cast<std::string>();
    while (!what.empty() && (what.back() == '\n' || what.back() == ' ')) what.pop_back();
    for (auto& c : what)
      if (c == '\n') c = ' ';
    const py::list frames = tb.attr("extract_tb")(e.trace());
    if (!frames.empty()) {
      const py::object last = frames[frames.size() - 1];
      what += " (" + py::str(last.attr("filename")).cast<std::string>() + ":" +
              py::str(last.attr("lineno")).cast<std::string>() + ")";
    }
    return what;
  } catch (...) {
    return e.what();
  }
}

/// What a Python class declares, read once when its type is first named.
/// Plain C++ values only: actors are made on pipeline threads, without the GIL.
struct ParamDecl {
  std::string name, kind, help;  // kind: double, int, bool, string, list<double|int|string>
  bool required = false;
  // The default, in the member of its kind.
  double number = 0;
  std::int64_t integer = 0;
  bool flag = false;
  std::string text;
  std::vector<double> numbers;
  std::vector<std::int64_t> integers;
  std::vector<std::string> texts;
  bool has_range = false;
  double min = 0, max = 0;
  std::vector<std::string> choices;
};
struct PortDecl {
  std::string name;
  const MessageType* type = nullptr;
  bool flag = false;  // an input: optional; an output: privileged
};
struct ClassDecl {
  std::string type;
  py::object cls;
  std::vector<PortDecl> inputs, outputs;
  std::vector<ParamDecl> params;
  bool agent = false, privileged_sink = false;
  std::optional<DefaultClock> clock;
};

template <class T>
std::unique_ptr<ParamBase> typed_param(Actor* owner, const ParamDecl& d, const T& default_value,
                                       const std::optional<Range>& range) {
  if (d.required) return std::make_unique<Param<T>>(owner, d.name, Required{}, d.help, range);
  return std::make_unique<Param<T>>(owner, d.name, default_value, d.help, range);
}

template <class E>
std::unique_ptr<ParamBase> list_param(Actor* owner, const ParamDecl& d, const std::vector<E>& default_value) {
  if (d.required) return std::make_unique<Param<std::vector<E>>>(owner, d.name, Required{}, d.help);
  return std::make_unique<Param<std::vector<E>>>(owner, d.name, default_value, d.help);
}

std::unique_ptr<ParamBase> make_param(Actor* owner, const ParamDecl& d) {
  const std::optional<Range> range = d.has_range ? std::optional<Range>(Range{d.min, d.max}) : std::nullopt;
  if (d.kind == "double") return typed_param(owner, d, d.number, range);
  if (d.kind == "int") return typed_param(owner, d, d.integer, range);
  if (d.kind == "bool") return typed_param(owner, d, d.flag, std::nullopt);
  if (d.kind == "string") {
    if (!d.required && !d.choices.empty())
      return std::make_unique<Param<std::string>>(owner, d.name, d.text, d.help, OneOf{d.choices});
    return typed_param(owner, d, d.text, std::nullopt);
  }
  if (d.kind == "list<double>") return list_param(owner, d, d.numbers);
  if (d.kind == "list<int>") return list_param(owner, d, d.integers);
  if (d.kind == "list<string>") return list_param(owner, d, d.texts);
  throw std::logic_error("parameter kind " + d.kind);  // feudalnav.actor.Param refuses any other
}

/// A parameter's assigned value, as Python sees it.
py::object param_value(const ParamBase* p) {
  if (auto* v = dynamic_cast<const Param<double>*>(p)) return py::float_(v->get());
  if (auto* v = dynamic_cast<const Param<std::int64_t>*>(p)) return py::int_(v->get());
  if (auto* v = dynamic_cast<const Param<bool>*>(p)) return py::bool_(v->get());
  if (auto* v = dynamic_cast<const Param<std::string>*>(p)) return py::str(v->get());
  if (auto* v = dynamic_cast<const Param<std::vector<double>>*>(p)) return py::cast(v->get());
  if (auto* v = dynamic_cast<const Param<std::vector<std::int64_t>>*>(p)) return py::cast(v->get());
  if (auto* v = dynamic_cast<const Param<std::vector<std::string>>*>(p)) return py::cast(v->get());
  return py::none();
}

/// A message for Python: an image as a read-only array over its pixels, anything else as XCDR2 bytes.
py::object to_python(const MessageType& type, const std::shared_ptr<const void>& msg) {
  if (!msg) return py::none();
  int w = 0, h = 0, c = 0, encoding = 0;
  const std::uint8_t* data = nullptr;
  if (type.as_image(msg.get(), w, h, c, encoding, data)) {
    auto* keep = new std::shared_ptr<const void>(msg);
    const py::capsule owner(keep, [](void* p) { delete static_cast<std::shared_ptr<const void>*>(p); });
    const std::vector<py::ssize_t> shape = {h, w, c};
    py::array a = encoding == 1 ? py::array(py::array_t<float>(shape, reinterpret_cast<const float*>(data), owner))
                                : py::array(py::array_t<std::uint8_t>(shape, data, owner));
    a.attr("setflags")(py::arg("write") = false);  // shared by every reader: never written
    return std::move(a);
  }
  const std::vector<std::uint8_t> cdr = to_cdr(type, msg.get());
  return py::bytes(reinterpret_cast<const char*>(cdr.data()), cdr.size());
}

/// A message from Python: XCDR2 bytes of `type`, or (for fn::Image) a uint8 or float32 array of
/// height x width (x channels).
std::shared_ptr<void> from_python(const MessageType& type, const py::handle& value, const std::string& port) {
  if (py::isinstance<py::bytes>(value)) {
    const std::string b = value.cast<std::string>();
    return from_cdr(type, reinterpret_cast<const std::uint8_t*>(b.data()), b.size());
  }
  if (type.name != message_type<fn_Image>().name || !py::isinstance<py::array>(value))
    throw std::runtime_error(port + " writes " + type.name + ": got " + py::str(py::type::of(value)).cast<std::string>());
  const auto a = py::array::ensure(value, py::array::c_style);
  if (!a || (a.ndim() != 2 && a.ndim() != 3))
    throw std::runtime_error(port + ": an image is an array of height x width (x channels)");
  const bool f32 = a.dtype().is(py::dtype::of<float>());
  if (!f32 && !a.dtype().is(py::dtype::of<std::uint8_t>()))
    throw std::runtime_error(port + ": an image is uint8 or float32, got " + py::str(a.dtype()).cast<std::string>());
  const auto h = std::uint32_t(a.shape(0)), w = std::uint32_t(a.shape(1)), c = std::uint32_t(a.ndim() == 3 ? a.shape(2) : 1);
  auto img = make_image(w, h, c, f32 ? 1 : 0);
  std::memcpy(pixels(*img), a.data(), std::size_t(a.nbytes()));
  return img;
}

class PythonActor : public Actor {
 public:
  explicit PythonActor(std::shared_ptr<const ClassDecl> decl) : decl_(std::move(decl)) {
    for (const auto& p : decl_->inputs) inputs_.push_back(std::make_unique<InputBase>(this, p.name, *p.type, !p.flag));
    for (const auto& p : decl_->outputs) outputs_.push_back(std::make_unique<OutputBase>(this, p.name, *p.type, p.flag));
    for (const auto& p : decl_->params) params_.push_back(make_param(this, p));
  }

  ~PythonActor() override {
    if (!self_ && !ctx_) return;
    py::gil_scoped_acquire gil;
    self_ = py::object();
    ctx_ = py::object();
  }

  bool is_agent() const override { return decl_->agent; }
  bool is_privileged_sink() const override { return decl_->privileged_sink; }

  void configure(Resources&) override {
    py::gil_scoped_acquire gil;
    call("configure", [&] {
      py::dict params;
      for (const auto& p : params_) params[py::str(p->name())] = param_value(p.get());
      self_ = decl_->cls();
      ctx_ = py::module_::import("feudalnav.actor").attr("_attach")(self_, params, host());
    });
  }

  void reset(const EpisodeInfo& episode) override {
    py::gil_scoped_acquire gil;
    call("reset", [&] { ctx_.attr("_reset")(episode.id, episode.seed, episode.spec, episode.pipeline); });
  }

  void fire(FireContext& context) override {
    py::gil_scoped_acquire gil;
    current_ = &context;
    try {
      call("fire", [&] { ctx_.attr("_fire")(context.tick()); });
    } catch (...) {
      current_ = nullptr;
      throw;
    }
    current_ = nullptr;
  }

  void close() override {
    if (!ctx_) return;
    py::gil_scoped_acquire gil;
    call("close", [&] { ctx_.attr("_close")(); });
  }

 private:
  /// Runs Python code; a Python exception becomes the episode's error, with its traceback.
  template <class F>
  void call(const char* what, F&& f) {
    try {
      f();
    } catch (py::error_already_set& e) {
      throw std::runtime_error("Python actor '" + name() + "' (" + decl_->type + ") raised in " + what + ":\n" +
                               python_error(e));
    }
  }

  FireContext& now(const char* what) const {
    if (!current_) throw std::runtime_error(std::string(what) + " is only possible inside fire()");
    return *current_;
  }

  /// The functions feudalnav.actor calls back into, made once per actor.
  py::dict host() {
    py::dict h;
    h["schema"] = idl_schema_text();
    h["name"] = name();
    h["inputs"] = [&] {
      py::list l;
      for (const auto& p : decl_->inputs) l.append(py::make_tuple(p.name, p.type->name));
      return l;
    }();
    h["outputs"] = [&] {
      py::list l;
      for (const auto& p : decl_->outputs) l.append(py::make_tuple(p.name, p.type->name));
      return l;
    }();
    h["latest"] = py::cpp_function([this](std::size_t i) {
      return to_python(inputs_.at(i)->type(), inputs_.at(i)->latest_erased());
    });
    h["received"] = py::cpp_function([this](std::size_t i) {
      py::list l;
      for (const auto& m : inputs_.at(i)->received_erased()) l.append(to_python(inputs_.at(i)->type(), m));
      return l;
    });
    h["write"] = py::cpp_function([this](std::size_t i, const py::object& value) {
      now("writing");
      OutputBase& out = *outputs_.at(i);
      auto msg = from_python(out.type(), value, name() + "." + out.name());
      out.write_erased(std::move(msg));
    });
    h["draw_seed"] = py::cpp_function([this] { return std::uint64_t(now("ctx.rng").rng()()); });
    h["end_episode"] = py::cpp_function([this](const std::string& reason) { now("ending the episode").end_episode(reason); });
    h["report"] = py::cpp_function([this](const std::string& key, const py::object& value) {
      FireContext& c = now("reporting");
      if (py::isinstance<py::str>(value)) c.report(key, value.cast<std::string>());
      else c.report(key, value.cast<double>());
    });
    return h;
  }

  std::shared_ptr<const ClassDecl> decl_;
  std::vector<std::unique_ptr<InputBase>> inputs_;
  std::vector<std::unique_ptr<OutputBase>> outputs_;
  std::vector<std::unique_ptr<ParamBase>> params_;
  py::object self_, ctx_;
  FireContext* current_ = nullptr;
};

/// Reads the class named by `type` ("python:module.Class") and what it declares.
ActorClass resolve_python_type(const std::string& type, const std::string& graph_file) {
  const std::string name = type.substr(std::strlen("python:"));
  const auto dot = name.rfind('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == name.size())
    throw std::runtime_error("'" + type + "' names no class: write python:module.Class");
  const std::string module = name.substr(0, dot), cls_name = name.substr(dot + 1);
  ensure_interpreter();
  py::gil_scoped_acquire gil;
  auto decl = std::make_shared<ClassDecl>();
  decl->type = type;
  std::string summary;
  std::string dir;
  try {
    // Beside the graph file first, then the interpreter's path (PYTHONPATH, the installed package).
    if (!graph_file.empty()) {
      dir = std::filesystem::absolute(std::filesystem::path(graph_file).parent_path()).lexically_normal().string();
      py::list path = py::module_::import("sys").attr("path");
      if (!path.contains(dir)) path.attr("insert")(0, dir);
    }
    py::object mod;
    try {
      mod = py::module_::import(module.c_str());
    } catch (py::error_already_set& e) {
      throw std::runtime_error("cannot import module '" + module + "' (searched " +
                               (dir.empty() ? std::string() : dir + " and ") + "PYTHONPATH): " + python_error_line(e));
    }
    if (!py::hasattr(mod, cls_name.c_str()))
      throw std::runtime_error("module '" + module + "' (" + py::str(mod.attr("__file__")).cast<std::string>() +
                               ") has no class '" + cls_name + "'");
    decl->cls = mod.attr(cls_name.c_str());
    // feudalnav.actor checks the declarations and hands them over as plain values.
    const py::dict d = py::module_::import("feudalnav.actor").attr("_declarations")(decl->cls, type);
    summary = d["summary"].cast<std::string>();
    decl->agent = d["agent"].cast<bool>();
    decl->privileged_sink = d["privileged_sink"].cast<bool>();
    if (!d["clock"].is_none()) {
      const py::dict c = d["clock"];
      decl->clock = DefaultClock{c["every"].cast<int>(), c["offset"].cast<int>(), c["on"].cast<std::string>(),
                                 c["hz"].cast<double>()};
    }
    const auto ports = [&](const char* key, std::vector<PortDecl>& out) {
      for (const auto& item : d[key]) {
        const auto t = item.cast<py::tuple>();
        PortDecl p{t[0].cast<std::string>(), find_message_type(t[1].cast<std::string>()), t[2].cast<bool>()};
        if (!p.type)
          throw std::runtime_error(type + ": port '" + p.name + "' has message type '" + t[1].cast<std::string>() +
                                   "', which no library registers (the IDL names, such as fn::Image or fn::Waypoint)");
        out.push_back(std::move(p));
      }
    };
    ports("inputs", decl->inputs);
    ports("outputs", decl->outputs);
    for (const auto& item : d["params"]) {
      const auto t = item.cast<py::dict>();
      ParamDecl p;
      p.name = t["name"].cast<std::string>();
      p.kind = t["kind"].cast<std::string>();
      p.help = t["help"].cast<std::string>();
      const py::object v = t["default"];
      p.required = v.is_none();
      if (!p.required) {
        if (p.kind == "double") p.number = v.cast<double>();
        else if (p.kind == "int") p.integer = v.cast<std::int64_t>();
        else if (p.kind == "bool") p.flag = v.cast<bool>();
        else if (p.kind == "string") p.text = v.cast<std::string>();
        else if (p.kind == "list<double>") p.numbers = v.cast<std::vector<double>>();
        else if (p.kind == "list<int>") p.integers = v.cast<std::vector<std::int64_t>>();
        else if (p.kind == "list<string>") p.texts = v.cast<std::vector<std::string>>();
        else throw std::runtime_error(type + ": parameter '" + p.name + "' has kind " + p.kind);
      }
      if (!t["range"].is_none()) {
        const auto r = t["range"].cast<std::pair<double, double>>();
        p.has_range = true, p.min = r.first, p.max = r.second;
      }
      p.choices = t["choices"].cast<std::vector<std::string>>();
      decl->params.push_back(std::move(p));
    }
  } catch (py::error_already_set& e) {
    throw std::runtime_error(type + ": " + python_error_line(e));
  }
  // Never freed: the registry outlives a Python caller's interpreter, which must not see a
  // reference dropped after its finalisation.
  std::shared_ptr<const ClassDecl> shared(new ClassDecl(std::move(*decl)), [](const ClassDecl*) {});
  return ActorClass{type, summary, "python", [shared] { return std::unique_ptr<Actor>(new PythonActor(shared)); },
                    shared->clock};
}

const bool registered = [] {
  ActorRegistry::instance().add_family(
      {"python:", "python:module.Class names a class written with feudalnav.actor; the module is searched beside the graph file, then on PYTHONPATH",
       "python", resolve_python_type});
  return true;
}();

}  // namespace
}  // namespace fn::python
