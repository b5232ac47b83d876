"""Actors written in Python, for FeudalNav graphs: `type: python:module.Class`.

    import numpy as np
    from feudalnav.actor import Actor, Input, Output, Param

    class Nearest(Actor):
        \"\"\"agent (mid level): waypoint at the nearest column of the depth image\"\"\"
        agent = True                                  # part of the agent: no ground truth may reach it
        depth = Input("fn::Image")                    # a read-only float32 array, height x width x 1
        goal = Input("fn::GoalMatch", optional=True)  # a typed object: goal.latest().confidence
        waypoint = Output("fn::Waypoint")
        row = Param(0.5, "height of the waypoint, as a share of the image", range=(0, 1))

        def fire(self, ctx):
            d = self.depth.latest()[:, :, 0]
            self.waypoint.write(x=float(np.argmin(d.mean(axis=0))) + 0.5, y=self.row * d.shape[0], source=0)

A graph names the class as `python:module.Class`; the module is found beside the graph file, then on
PYTHONPATH. Ports and parameters are declared as class attributes, with the message types' IDL names
and the parameter types of C++ actors (double, int, bool, string, lists of them), so the validator
checks a Python actor like any other, at the graph's file:line: wiring, message types, unknown or
missing parameters and their ranges, and the privileged-channel audit (`agent = True`). A class may
declare its clock (`clock = {"every": 2}`), which a graph's `clock:` replaces.

At run time each pipeline makes one instance; after its parameters are set (as attributes: `self.row`)
the framework calls configure(), then per episode reset(episode) and fire(ctx) on the actor's clock,
and close() at the end; all four are optional but fire. `ctx.rng` is a NumPy Generator seeded from the
episode's seed and the actor's name, so a seed fixes the run whatever the threads or placement. An
exception fails that episode, with the Python traceback and the actor's name; the other episodes go on.
"""
import numpy as np

from .messages import MessageTypes

__all__ = ["Actor", "Context", "Episode", "Input", "Output", "Param", "message_types"]

_TYPES = {}  # IDL text -> MessageTypes


def message_types(schema):
    """The MessageTypes of an IDL text (parsed once)."""
    if schema not in _TYPES:
        _TYPES[schema] = MessageTypes(schema)
    return _TYPES[schema]


class Input:
    """An input port of message type `type` (an IDL name such as "fn::Image"); `optional` ones may
    stay unconnected. On an instance: latest() (the newest message this episode, or None),
    received() (the messages since the actor last fired, oldest first) and fresh()."""

    def __init__(self, type, optional=False):
        self.type, self.optional, self.name = str(type), bool(optional), None

    def __set_name__(self, owner, name):
        self.name = name


class Output:
    """An output port of message type `type`; `privileged` marks ground truth, which no agent actor
    may read. On an instance: write(message=None, **fields): a typed message, a dict, or the fields
    as keywords (an fn::Image output takes a uint8 or float32 array of height x width (x channels))."""

    def __init__(self, type, privileged=False):
        self.type, self.privileged, self.name = str(type), bool(privileged), None

    def __set_name__(self, owner, name):
        self.name = name


_KINDS = {float: "double", int: "int", bool: "bool", str: "string"}


class Param:
    """A parameter with a default (its type follows: float -> double, int, bool, str -> string, or a
    list of one of them), or `required=True` with `type=`. `range=(min, max)` bounds a number,
    `choices=[...]` the words a string may take."""

    def __init__(self, default=None, help="", *, type=None, required=False, range=None, choices=None):
        if required:
            if type is None:
                raise TypeError("a required Param needs type= (float, int, bool, str, or [float] ...)")
            default = None
        elif default is None:
            raise TypeError("a Param needs a default, or required=True")
        kind_of = type if type is not None else (
            [default[0].__class__ if default else float] if isinstance(default, (list, tuple)) else default.__class__)
        if isinstance(kind_of, list):
            if len(kind_of) != 1 or kind_of[0] not in (float, int, str):
                raise TypeError(f"a list Param holds float, int or str, got {kind_of}")
            self.kind = "list<" + _KINDS[kind_of[0]] + ">"
            default = None if default is None else [kind_of[0](v) for v in default]
        elif kind_of in _KINDS:
            self.kind = _KINDS[kind_of]
            default = None if default is None else kind_of(default)
        else:
            raise TypeError(f"a Param is a float, int, bool, str or a list of them, got {kind_of!r}")
        if range is not None and self.kind not in ("double", "int"):
            raise TypeError("range= bounds a float or int Param")
        if choices is not None and self.kind != "string":
            raise TypeError("choices= is for a str Param")
        if choices is not None and default is not None and default not in choices:
            raise TypeError(f"default {default!r} is not among choices {list(choices)}")
        self.default, self.help, self.name = default, str(help), None
        self.range = None if range is None else (float(range[0]), float(range[1]))
        self.choices = [str(c) for c in choices or []]

    def __set_name__(self, owner, name):
        self.name = name


class Actor:
    """Base of a Python actor (see the module's help). Class attributes: `agent = True` for a part
    of the agent, `privileged_sink = True` for a judge that may read ground truth, `clock` the
    clock it fires on when the graph gives it none ({"every": 2}, {"on": "depth"}; default: every
    tick)."""

    agent = False
    privileged_sink = False
    clock = None

    def configure(self):
        pass

    def reset(self, episode):
        pass

    def fire(self, ctx):
        raise NotImplementedError(f"{type(self).__name__} has no fire(ctx)")

    def close(self):
        pass


class Episode:
    """The episode being run: id, seed, spec (the simulator's episode, as text) and pipeline."""

    def __init__(self, id, seed, spec, pipeline):
        self.id, self.seed, self.spec, self.pipeline = id, seed, spec, pipeline

    def __repr__(self):
        return f"Episode(id={self.id}, seed={self.seed}, pipeline={self.pipeline})"


class Context:
    """Handed to fire(): `tick`, `episode`, `name` (the actor's, in the graph), `rng` (a NumPy
    Generator seeded per episode and actor), end_episode(reason) and report(key, value) (a number or
    text in the episode's results)."""

    def __init__(self, host):
        self._host, self.tick, self.episode, self._rng = host, 0, None, None
        self.name = host["name"]

    @property
    def rng(self):
        if self._rng is None:  # drawn at first use in the episode: a seed fixes the run
            self._rng = np.random.default_rng(self._host["draw_seed"]())
        return self._rng

    def end_episode(self, reason="done"):
        self._host["end_episode"](str(reason))

    def report(self, key, value):
        self._host["report"](str(key), value if isinstance(value, str) else float(value))


class _BoundInput:
    def __init__(self, host, index, name, type_name, types):
        self._host, self._index, self.name, self.type = host, index, name, type_name
        self._decode = None if type_name == "fn::Image" else (lambda b: types.decode(type_name, b))

    def _value(self, raw):
        return raw if raw is None or self._decode is None else self._decode(raw)

    def latest(self):
        return self._value(self._host["latest"](self._index))

    def received(self):
        return [self._value(m) for m in self._host["received"](self._index)]

    def fresh(self):
        return len(self._host["received"](self._index)) > 0

    def __repr__(self):
        return f"<input {self.name}: {self.type}>"


class _BoundOutput:
    def __init__(self, host, index, name, type_name, types):
        self._host, self._index, self.name, self.type, self._types = host, index, name, type_name, types

    def write(self, message=None, **fields):
        if message is None:
            message = self._types[self.type](**fields)
        elif fields:
            raise TypeError("write() takes a message or fields, not both")
        if isinstance(message, np.ndarray):
            self._host["write"](self._index, message)
            return
        if not isinstance(message, dict) and getattr(message, "idl_name", None) != self.type:
            raise TypeError(f"output {self.name} writes {self.type}, got {type(message).__name__}")
        self._host["write"](self._index, self._types.encode(message, self.type))

    def __repr__(self):
        return f"<output {self.name}: {self.type}>"


def _declared(cls, kind):
    seen, out = set(), []
    for klass in reversed(cls.__mro__):  # declaration order, base classes first
        for name, value in vars(klass).items():
            if isinstance(value, kind) and name not in seen:
                seen.add(name)
                out.append((name, value))
    return out


def _clock(cls, type_name):
    """The class's own clock ({"every": 2}, {"on": "depth"}, {"hz": 10}), checked as a graph's is."""
    clock = getattr(cls, "clock", None)
    if clock is None:
        return None
    if not isinstance(clock, dict) or set(clock) - {"every", "offset", "on", "hz"}:
        raise TypeError(f"{type_name}.clock is a dict of every, offset, on and hz, e.g. {{'every': 2}}; got {clock!r}")
    every, offset = clock.get("every", 1), clock.get("offset", 0)
    if not isinstance(every, int) or every < 1 or not isinstance(offset, int) or not 0 <= offset < every:
        raise TypeError(f"{type_name}.clock: every is an int >= 1 and offset one in [0, every); got {clock!r}")
    if "on" in clock and ("every" in clock or not isinstance(clock["on"], str)):
        raise TypeError(f"{type_name}.clock: `on` names an input, without `every`; got {clock!r}")
    hz = float(clock.get("hz", 0))
    if "hz" in clock and not 1e-3 <= hz <= 1e4:
        raise TypeError(f"{type_name}.clock: hz is in [0.001, 10000]; got {clock!r}")
    return {"every": every, "offset": offset, "on": clock.get("on", ""), "hz": hz}


def _declarations(cls, type_name):
    """What `cls` declares, as plain values for the C++ side (called when a graph names it)."""
    if not isinstance(cls, type):
        raise TypeError(f"{type_name} is not a class")
    if not callable(getattr(cls, "fire", None)):
        raise TypeError(f"{type_name} has no fire(self, ctx) method")
    doc = (cls.__doc__ or "").strip().splitlines()
    return {
        "summary": doc[0] if doc else f"Python actor {cls.__module__}.{cls.__qualname__}",
        "agent": bool(getattr(cls, "agent", False)),
        "privileged_sink": bool(getattr(cls, "privileged_sink", False)),
        "clock": _clock(cls, type_name),
        "inputs": [(n, p.type, p.optional) for n, p in _declared(cls, Input)],
        "outputs": [(n, p.type, p.privileged) for n, p in _declared(cls, Output)],
        "params": [{"name": n, "kind": p.kind, "help": p.help, "default": p.default, "range": p.range,
                    "choices": p.choices} for n, p in _declared(cls, Param)],
    }


class _Runner:
    """Drives one instance for the C++ actor: the object its configure() made."""

    def __init__(self, instance, host):
        self._instance, self._ctx = instance, Context(host)

    def _reset(self, id, seed, spec, pipeline):
        self._ctx.episode, self._ctx._rng = Episode(id, seed, spec, pipeline), None
        self._instance.reset(self._ctx.episode)

    def _fire(self, tick):
        self._ctx.tick = tick
        self._instance.fire(self._ctx)

    def _close(self):
        self._instance.close()


def _attach(instance, params, host):
    """Sets a new instance's parameters and ports, calls its configure(), and returns its runner."""
    types = message_types(host["schema"])
    for name, value in params.items():
        setattr(instance, name, value)
    for i, (name, type_name) in enumerate(host["inputs"]):
        setattr(instance, name, _BoundInput(host, i, name, type_name, types))
    for i, (name, type_name) in enumerate(host["outputs"]):
        setattr(instance, name, _BoundOutput(host, i, name, type_name, types))
    instance.configure()
    return _Runner(instance, host)
