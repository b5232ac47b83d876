"""FeudalNav from Python: load, check and run agent graphs with the C++ core.

    import feudalnav
    problems = feudalnav.validate("graphs/feudalnav.yaml")      # [] when the graph is sound
    graph = feudalnav.Graph.load("graphs/examples/counter_chain.yaml", set={"source.step": 2})
    results = graph.run(episodes=4, seed=1, threads=2)           # dicts, as results.jsonl holds them
    rows = feudalnav.read_results("results/main-5/results.jsonl")
    table = feudalnav.bench("configs/main.yaml")                 # the table's rows; table.frame() in pandas
    for channel, stamp, message in feudalnav.read_recording("run.mcap"): ...  # images as NumPy arrays
    env = feudalnav.ImageGoalEnv(episodes="data/episodes/test-5-of-100")  # reset() / step(), Gymnasium-shaped

Graphs, parameters and results are those of the `feudalnav` command (docs/FRAMEWORK.md): the same
loader, validator and executor, and every actor type the command has. Actors written in Python are
declared with feudalnav.actor (`type: python:module.Class` in a graph).
"""
import collections
import importlib
import json
import os


def _native():
    # Imported on first use, not with the package: the feudalnav command's own interpreter imports
    # feudalnav.actor for Python actors, and must not load a second copy of the C++ core.
    return importlib.import_module("._feudalnav", __name__)


def __getattr__(name):
    if name == "Diagnostic":
        return _native().Diagnostic
    if name in ("ImageGoalEnv", "VectorEnv"):
        from . import env
        return getattr(env, name)
    raise AttributeError(f"module 'feudalnav' has no attribute '{name}'")

__all__ = ["BenchTable", "Diagnostic", "Graph", "GraphError", "ImageGoalEnv", "Message", "Recorded", "VectorEnv",
           "bench", "read_recording", "read_results", "validate"]


class GraphError(ValueError):
    """A graph that cannot run: `diagnostics` lists every problem (file, line, column, message, fix)."""

    def __init__(self, diagnostics):
        self.diagnostics = list(diagnostics)
        super().__init__("\n".join(str(d) for d in self.diagnostics))


def validate(path, set=None):
    """The problems of the graph file at `path` (with `set` applied), as `feudalnav validate` prints
    them: a list of Diagnostic, empty when the graph is sound."""
    return list(_native()._validate(str(path), set))


class Graph:
    """An agent graph loaded from its YAML file and checked against the actor types."""

    def __init__(self, native):
        self._native = native

    @staticmethod
    def load(path, set=None):
        """Loads and validates the graph at `path`. `set` maps "actor.param" to a value (a number,
        a string, True/False or a list), as `--set` does. Raises GraphError listing every problem."""
        problems = validate(path, set)
        if problems:
            raise GraphError(problems)
        return Graph(_native()._Graph.load(str(path), set))

    name = property(lambda self: self._native.name, doc="the graph's name")
    file = property(lambda self: self._native.file, doc="the file it was read from")
    mode = property(lambda self: self._native.mode, doc="lockstep or free_running")
    max_ticks = property(lambda self: self._native.max_ticks, doc="the tick limit of an episode")
    actors = property(lambda self: self._native.actors, doc="{actor name: actor type}")

    def run(self, episodes=4, seed=1, threads=0, pipelines=0, digest=False, ids=None, on_result=None):
        """Runs `episodes` episodes (ids 0..episodes-1, or the ids in `ids`, each seeded from `seed`
        and its id) on `pipelines` graph instances sharing `threads` cores (0: this machine's), and
        returns their results in episode order: dicts with the fields of `feudalnav run`'s
        results.jsonl. `digest` adds each channel's digest (equal digests: bit-identical messages).
        `on_result(record)` is called as each episode completes. The seed fixes the results,
        whatever the threads and pipelines."""
        return self._native.run(int(episodes), int(seed), int(threads), int(pipelines), bool(digest),
                                None if ids is None else [int(i) for i in ids], on_result)

    def __repr__(self):
        return f"<Graph {self.name} from {self.file}: {len(self.actors)} actors>"


def read_results(path):
    """The records of a results.jsonl file (of `feudalnav run` or `feudalnav bench`) as dicts. A
    last line cut short (a run still writing) is left out; any other unreadable line raises
    ValueError naming the file and line."""
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    records = []
    for number, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            records.append(json.loads(line))
        except ValueError as e:
            if number == len(lines):  # no newline after it: a write cut by a kill
                continue
            raise ValueError(f"{path}:{number}: not a result record ({e})") from None
    return records


class BenchTable(list):
    """A benchmark's table as records, one per graph and column of the paper's table (the
    categories, "straight", "curved" and "all"): graph, column, episodes, failed, success and SPL
    in %, each with its 95 % interval (success_low/high: Wilson; spl_low/high: bootstrap). `out`
    is the output directory, `status` the command's exit status (1 when an episode, a drawing or
    the chart failed), `summary` the whole table.json."""

    def __init__(self, summary, out, status):
        super().__init__()
        self.summary, self.out, self.status = summary, out, status
        for g in summary.get("graphs", []):
            for column, c in g["columns"].items():
                self.append({"graph": g["name"], "column": column, "episodes": c["episodes"],
                             "failed": c["failed"], "success": c.get("success"),
                             "success_low": (c.get("success_ci") or [None, None])[0],
                             "success_high": (c.get("success_ci") or [None, None])[1],
                             "spl": c.get("spl"), "spl_low": (c.get("spl_ci") or [None, None])[0],
                             "spl_high": (c.get("spl_ci") or [None, None])[1]})

    def frame(self):
        """The records as a pandas DataFrame (Debian: python3-pandas)."""
        try:
            import pandas
        except ImportError:
            raise ImportError("BenchTable.frame() needs pandas (Debian: apt-get install python3-pandas); "
                              "the table is also this list of dicts") from None
        return pandas.DataFrame(list(self))


def bench(config, shard=None, out=None, threads=None, per_category=None, quiet=True):
    """Runs (or resumes) the benchmark `config` as `feudalnav bench CONFIG` does, and returns its
    table as a BenchTable. Every finished episode is in OUT/results.jsonl as it completes, so an
    interrupted call resumes where it stopped. `shard` is "I/N" (one shard of a cluster job),
    `out` replaces the config's output directory, `threads` and `per_category` its values. Raises
    GraphError-like ValueError for a malformed config or graph, RuntimeError when OUT holds
    another benchmark."""
    status, directory = _native()._bench(str(config), shard or "", str(out or ""), -1 if threads is None else int(threads),
                               0 if per_category is None else int(per_category), bool(quiet))
    with open(os.path.join(directory, "table.json"), encoding="utf-8") as f:
        summary = json.load(f)
    return BenchTable(summary, directory, status)


Recorded = collections.namedtuple("Recorded", "channel stamp message")
Recorded.__doc__ = """One recorded message: its channel ("actor.port"), its stamp (episode, tick), and the message:
a NumPy array for an image, a Message otherwise."""
Message = collections.namedtuple("Message", "type summary cdr")
Message.__doc__ = """A recorded message that is not an image: its IDL type ("fn::Action"), the one-line summary
`feudalnav tap` prints, and its bytes as XCDR2 (what DDS carries; the schema is in framework/idl/)."""


def read_recording(path):
    """The messages of a recording (`feudalnav run --record`, `bench --record`; MCAP, or the
    FNREC1 format of earlier versions), in the order they were written, as Recorded tuples
    (channel, (episode, tick), message). An image (fn::Image) is a read-only NumPy array of
    height x width x channels, uint8 or float32 (depth), over the recording's own pixels; any
    other message is a Message. Raises RuntimeError naming the file and the first problem."""
    out = []
    for channel, episode, tick, type_name, summary, image, cdr in _native()._read_recording(str(path)):
        out.append(Recorded(channel, (episode, tick), image if image is not None else Message(type_name, summary, cdr)))
    return out
