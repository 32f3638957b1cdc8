"""btcheck in a Python process: simulate, check, lint, convert and score behaviour trees.

The work is done by btcheck's C++ library (the compiled module ``btcheck._btcheck``); results
come back as the JSON the command line prints, so ``simulate(...).to_dict()`` equals
``btcheck simulate --format json``. Domains and tasks are objects loaded once and reused by
every call. Unusable input raises :class:`InputError` with ``file``, ``line`` and ``column``.
The GIL is released while the library works. See docs/python.md.
"""

from __future__ import annotations

import json
import os
import sys
from typing import Any, Callable, Iterable, Optional, Sequence, Union

from . import _btcheck
from ._btcheck import Domain, InputError, Task

__version__ = _btcheck.__version__

__all__ = [
    "CheckResult",
    "ConversionError",
    "Domain",
    "InputError",
    "LintResult",
    "Record",
    "ScoreResult",
    "Scorer",
    "SimulationResult",
    "Task",
    "check",
    "convert",
    "lint",
    "load_domain",
    "load_task",
    "score",
    "simulate",
]

PathOrText = Union[str, "os.PathLike[str]"]
Progress = Union[None, bool, str, Callable[[int, int], Any]]


class Record(dict):
    """A JSON object of btcheck's output: a dict whose keys are also attributes."""

    def __getattr__(self, name: str) -> Any:
        try:
            return self[name]
        except KeyError:
            raise AttributeError(name) from None


def _records(text: str) -> Any:
    return json.loads(text, object_hook=Record)


def _is_text(value: str) -> bool:
    stripped = value.lstrip()
    return "\n" in value or stripped[:1] in ("<", "{", "(")


def _input(tree: PathOrText, name: Optional[str], context: Sequence[PathOrText] = (),
           include_roots: Sequence[PathOrText] = ()) -> "_btcheck.Input":
    """A tree or an answer: a path (os.PathLike, or a str without a newline that does not start
    with `<`, `{` or `(`), or its text, named `name` in findings (its extension says what it is:
    .xml a tree, .py code, anything else a JSON answer)."""
    given = _btcheck.Input()
    if isinstance(tree, str) and _is_text(tree):
        given.text = tree
        if name is None:
            name = "tree.xml" if tree.lstrip().startswith("<") else (
                "answer.json" if tree.lstrip().startswith("{") else "answer.py")
        given.name = name
    else:
        given.path = os.fspath(tree)
    given.context = [os.fspath(p) for p in context]
    given.include_roots = [os.fspath(p) for p in include_roots]
    return given


def load_domain(path_or_text: PathOrText, *, name: Optional[str] = None,
                annotates: Optional[PathOrText] = None,
                single_initial_state: bool = False) -> Domain:
    """A domain (PDDL, JSON, a BeSimulator task or annotation), from a file or from its text."""
    is_text = isinstance(path_or_text, str) and _is_text(path_or_text)
    return _btcheck.load_domain(os.fspath(path_or_text), is_text, name or "",
                                os.fspath(annotates) if annotates else "", single_initial_state)


def load_task(domain: Union[Domain, PathOrText], path: PathOrText, *,
              annotates: Optional[PathOrText] = None,
              single_initial_state: bool = False) -> Task:
    """A task of `domain` (a Domain, loaded once for many tasks, or its path)."""
    if isinstance(domain, Domain):
        return _btcheck.load_task(domain, os.fspath(path))
    return _btcheck.load_domain_and_task(os.fspath(domain), os.fspath(path),
                                         os.fspath(annotates) if annotates else "",
                                         single_initial_state)


def _task(domain: Union[None, Domain, PathOrText], task: Union[Task, PathOrText, None]) -> Task:
    if isinstance(task, Task):
        return task
    if task is None or domain is None:
        raise TypeError("give task= (a btcheck.Task, or a task file with domain=)")
    return load_task(domain, task)


def _code_options(allow_and_or: bool, main: Optional[str],
                  selection: Optional[PathOrText]) -> "_btcheck.CodeOptions":
    code = _btcheck.CodeOptions()
    code.allow_and_or = allow_and_or
    code.main = main or ""
    code.selection = os.fspath(selection) if selection else ""
    return code


class SimulationResult:
    """What `btcheck simulate` reports: the verdict, counts per verdict, counterexamples (trace,
    reason, the failing node's line and code line), coverage, and the findings of Code-BT code
    (which, when it breaks the rules, is not simulated: ``simulated`` is False)."""

    def __init__(self, checked: "_btcheck.Checked") -> None:
        self._checked = checked
        self._json: Optional[str] = None

    def to_json(self) -> str:
        """The bytes `btcheck simulate --format json` prints."""
        if self._json is None:
            self._json = self._checked.json()
        return self._json

    def to_dict(self) -> dict:
        """`btcheck simulate --format json`'s output as Python objects."""
        return _records(self.to_json())

    def text(self) -> str:
        """The text `btcheck simulate` prints (with ``trace=True``, every tick)."""
        return self._checked.text()

    def feedback(self) -> str:
        """The block `--format feedback` prints for an LLM's next prompt."""
        return self._checked.feedback()

    @property
    def simulated(self) -> bool:
        return self._checked.simulated

    @property
    def verdict(self) -> str:
        """good, bad_logic, unreachable or stuck; lint_error when not simulated."""
        return self._checked.verdict

    @property
    def stage(self) -> str:
        return self._checked.stage

    def _get(self, key: str, default: Any) -> Any:
        return self.to_dict().get(key, default)

    @property
    def counts(self) -> dict:
        return dict(self._get("counts", {}))

    @property
    def initial_states(self) -> int:
        return self._get("initial_states", 0)

    @property
    def counterexamples(self) -> list:
        return list(self._get("counterexamples", []))

    @property
    def coverage(self) -> list:
        return list(self._get("coverage", []))

    @property
    def quality(self) -> Optional[dict]:
        return self._get("quality", None)

    @property
    def findings(self) -> list:
        if not self.simulated:
            return list(self._get("findings", []))
        return list(_records(self._checked.check_json()).get("findings", []))

    def __repr__(self) -> str:
        return f"<btcheck.SimulationResult verdict={self.verdict} counts={self.counts}>"


def _run_options(vary, oneof, max_ticks, max_states, tick_ms, threads, memo_mb, memoize, hints,
                 coverage, stats, trace, code) -> "_btcheck.RunOptions":
    options = _btcheck.RunOptions()
    options.vary = list(vary)
    options.oneof = list(oneof)
    options.max_ticks = max_ticks
    options.max_states = max_states
    options.tick_ms = tick_ms
    options.threads = threads
    options.memo_mb = memo_mb
    options.memoize = memoize
    options.hints = hints
    options.coverage = coverage
    options.stats = stats
    options.trace = trace
    options.code = code
    return options


def simulate(tree: PathOrText, domain: Union[None, Domain, PathOrText] = None,
             task: Union[Task, PathOrText, None] = None, *, name: Optional[str] = None,
             context: Sequence[PathOrText] = (), include_roots: Sequence[PathOrText] = (),
             vary: Iterable[str] = (), oneof: Iterable[str] = (), max_ticks: int = 10000,
             max_states: int = 1 << 32, tick_ms: int = 100, threads: int = 0,
             memo_mb: int = 1024, memoize: bool = True, hints: bool = True,
             coverage: bool = True, stats: bool = False, trace: bool = False,
             allow_and_or: bool = False, main: Optional[str] = None,
             selection: Optional[PathOrText] = None) -> SimulationResult:
    """`btcheck simulate TREE --domain D --task T`: tick a tree (XML, or Code-BT code) over
    every initial state of a task. The options are the command's, by the same names."""
    loaded = _task(domain, task)
    options = _run_options(vary, oneof, max_ticks, max_states, tick_ms, threads, memo_mb,
                           memoize, hints, coverage, stats, trace,
                           _code_options(allow_and_or, main, selection))
    return SimulationResult(_btcheck.simulate(_input(tree, name, context, include_roots), loaded,
                                              options))


class CheckResult:
    """`btcheck check`'s one document for a generation loop: the answer's kind, how far it got
    (stage), the verdict, its findings, the simulation and the feedback for the next prompt."""

    def __init__(self, checked: "_btcheck.Checked") -> None:
        self._checked = checked
        self._dict: Optional[dict] = None

    def to_json(self) -> str:
        return self._checked.check_json()

    def to_dict(self) -> dict:
        if self._dict is None:
            self._dict = _records(self.to_json())
        return self._dict

    verdict = property(lambda self: self._checked.verdict)
    stage = property(lambda self: self._checked.stage)
    simulated = property(lambda self: self._checked.simulated)
    findings = property(lambda self: list(self.to_dict()["findings"]))
    feedback = property(lambda self: self.to_dict()["feedback"])
    simulation = property(lambda self: self.to_dict()["simulation"])

    def __repr__(self) -> str:
        return f"<btcheck.CheckResult stage={self.stage} verdict={self.verdict}>"


def check(answer: PathOrText, domain: Union[None, Domain, PathOrText] = None,
          task: Union[Task, PathOrText, None] = None, *, name: Optional[str] = None,
          context: Sequence[PathOrText] = (), include_roots: Sequence[PathOrText] = (),
          max_ticks: int = 10000, threads: int = 0, trace: bool = False,
          allow_and_or: bool = False, main: Optional[str] = None,
          selection: Optional[PathOrText] = None) -> CheckResult:
    """`btcheck check ANSWER`: an LLM's answer (Code-BT code, a JSON answer or tree XML, as a
    file or as text) through format, syntax, rules and simulation."""
    loaded = _task(domain, task)
    options = _run_options((), (), max_ticks, 1 << 32, 100, threads, 1024, True, True, True,
                           False, trace, _code_options(allow_and_or, main, selection))
    return CheckResult(_btcheck.check(_input(answer, name, context, include_roots), loaded,
                                      options))


class LintResult:
    """Findings as `btcheck lint --format json` lists them (ruff's shape: code, message,
    severity, filename, location, end_location, fix, help, url), sorted."""

    def __init__(self, json_text: str, text: str) -> None:
        self._json = json_text
        self._text = text
        self.findings = _records(json_text)

    def to_dict(self) -> list:
        return _records(self._json)

    def to_json(self) -> str:
        return self._json

    def text(self) -> str:
        return self._text

    @property
    def errors(self) -> list:
        return [f for f in self.findings if f["severity"] == "error"]

    def __iter__(self):
        return iter(self.findings)

    def __len__(self) -> int:
        return len(self.findings)

    def __repr__(self) -> str:
        return f"<btcheck.LintResult {len(self.findings)} findings>"


def lint(tree: PathOrText, domain: Union[None, Domain, PathOrText] = None,
         task: Union[Task, PathOrText, None] = None, *, name: Optional[str] = None,
         context: Sequence[PathOrText] = (), include_roots: Sequence[PathOrText] = (),
         select: Iterable[str] = (), ignore: Iterable[str] = (),
         blackboard: Iterable[str] = (), profile: Optional[str] = None, max_depth: int = 32,
         allow_and_or: bool = False, main: Optional[str] = None,
         selection: Optional[PathOrText] = None) -> LintResult:
    """`btcheck lint FILE`: the tree verifier's findings for XML, the Code-BT linter's for code
    (which needs a domain). Fixes are in each finding's ``fix``."""
    if isinstance(task, Task):
        loaded_task, loaded_domain = task, None
    elif task is not None:
        loaded_task, loaded_domain = _task(domain, task), None
    else:
        loaded_task = None
        loaded_domain = domain if isinstance(domain, Domain) or domain is None else load_domain(
            domain)
    if profile not in (None, "tamp"):
        raise ValueError(f"unknown profile {profile!r}: the one profile is 'tamp'")
    options = _btcheck.LintOptions()
    options.select = list(select)
    options.ignore = list(ignore)
    options.blackboard = list(blackboard)
    options.tamp_profile = profile == "tamp"
    options.max_depth = max_depth
    options.code = _code_options(allow_and_or, main, selection)
    json_text, text = _btcheck.lint(_input(tree, name, context, include_roots), loaded_domain,
                                    loaded_task, options)
    return LintResult(json_text, text)


class ConversionError(Exception):
    """Code-BT code that breaks the rules: nothing was converted. ``findings`` says why."""

    def __init__(self, findings: list, text: str) -> None:
        super().__init__("not converted: the code has errors\n" + text)
        self.findings = findings


def convert(source: PathOrText, domain: Union[None, Domain, PathOrText] = None, *,
            name: Optional[str] = None, dialect: str = "v4", context: Sequence[PathOrText] = (),
            include_roots: Sequence[PathOrText] = (), allow_and_or: bool = False,
            main: Optional[str] = None, selection: Optional[PathOrText] = None) -> str:
    """`btcheck convert`: Code-BT code to tree XML (in `dialect`: v4, v3, besim), or tree XML to
    Code-BT code. Raises ConversionError when the code breaks the rules."""
    if domain is not None and not isinstance(domain, Domain):
        domain = load_domain(domain)
    converted = _btcheck.convert(_input(source, name, context, include_roots), domain, dialect,
                                 _code_options(allow_and_or, main, selection))
    if converted.output is None:
        raise ConversionError(_records(converted.findings_json), converted.findings_text)
    return converted.output


# ---- Scoring datasets.

def _tqdm_progress(total_hint: Optional[int] = None) -> Optional[Callable[[int, int], None]]:
    try:
        from tqdm import tqdm  # type: ignore
    except ImportError:
        return None
    bar = None

    def update(done: int, total: int) -> None:
        nonlocal bar
        if bar is None:
            bar = tqdm(total=total, unit="rows", file=sys.stderr, leave=False)
        bar.update(done - bar.n)
        if done >= total:
            bar.close()

    return update


def progress_callback(progress: Progress) -> Optional[Callable[[int, int], None]]:
    """The progress reporter a `progress=` argument asks for: a callable (called with rows done
    and the total), True (tqdm when installed, else a line on stderr), False or None (none), or
    "auto" (tqdm on a terminal's stderr only, as the command line shows its bar)."""
    if callable(progress):
        return progress
    if progress == "auto":
        if not (hasattr(sys.stderr, "isatty") and sys.stderr.isatty()):
            return None
        progress = True
    if progress is True:
        bar = _tqdm_progress()
        if bar is not None:
            return bar

        def line(done: int, total: int) -> None:
            sys.stderr.write(f"\r{done}/{total} rows" + ("\n" if done >= total else ""))
            sys.stderr.flush()

        return line
    if progress in (None, False):
        return None
    raise ValueError(f"progress= takes a callable, True, False, None or 'auto', not {progress!r}")


def score_options(max_ticks: int = 10000, max_states: int = 1 << 32, memo_mb: int = 256,
                  lint: bool = True,
                  single_initial_state: bool = False) -> "_btcheck.ScoreOptions":
    options = _btcheck.ScoreOptions()
    options.max_ticks = max_ticks
    options.max_states = max_states
    options.memo_bytes = memo_mb << 20
    options.lint_trees = lint
    options.single_initial_state = single_initial_state
    return options


class ScoreResult:
    """The records of a scored dataset in row order (``lines``: each as `btcheck score -o`
    writes it) and their summary."""

    def __init__(self, lines: list) -> None:
        self.lines = lines
        self._records: Optional[list] = None

    @property
    def records(self) -> list:
        if self._records is None:
            self._records = [_records(line) for line in self.lines]
        return self._records

    def to_jsonl(self) -> str:
        """The bytes `btcheck score -o FILE` writes."""
        return "".join(line + "\n" for line in self.lines)

    def summary(self, format: str = "text", group_by: Sequence[str] = ()) -> str:
        """The summary `btcheck score --summary FORMAT --group-by ...` prints."""
        return _btcheck.summarize(self.lines, list(group_by), format)[0]

    def summary_dict(self, group_by: Sequence[str] = ()) -> dict:
        return _records(self.summary("json", group_by))

    def exit_code(self) -> int:
        """0 when every record with an expectation matched it, else 1 (as `btcheck score`)."""
        return _btcheck.summarize(self.lines, [], "json")[1]

    def __len__(self) -> int:
        return len(self.lines)

    def __repr__(self) -> str:
        return f"<btcheck.ScoreResult {len(self.lines)} records>"


def _dataset_args(rows: Union[PathOrText, Iterable[dict]], base: Optional[PathOrText]):
    if isinstance(rows, (str, os.PathLike)):
        return os.fspath(rows), None, os.fspath(rows)
    text = "".join(json.dumps(row, ensure_ascii=False, separators=(",", ":")) + "\n"
                   for row in rows)
    file = os.path.join(os.fspath(base), "<rows>") if base is not None else "<rows>"
    return None, text, file


class Scorer:
    """Scores datasets, keeping loaded domains and tasks between calls (a loop that scores
    batches reloads nothing). The options are `btcheck score`'s."""

    def __init__(self, *, max_ticks: int = 10000, max_states: int = 1 << 32,
                 memo_mb: int = 256, lint: bool = True,
                 single_initial_state: bool = False) -> None:
        self._scorer = _btcheck.Scorer(score_options(max_ticks, max_states, memo_mb, lint,
                                                     single_initial_state))

    def score(self, rows: Union[PathOrText, Iterable[dict]], *, jobs: int = 0,
              time: bool = True, progress: Progress = "auto",
              base: Optional[PathOrText] = None) -> ScoreResult:
        """Scores a dataset file (JSONL or a manifest) or rows given as dicts (their paths
        relative to `base`, default the working directory). ``time=False`` leaves time_ms out,
        as --no-time does."""
        path, text, file = _dataset_args(rows, base)
        jobs = jobs if jobs > 0 else (os.cpu_count() or 1)
        lines = self._scorer.score_dataset(path, text, file, jobs, time,
                                           progress_callback(progress))
        return ScoreResult(lines)


def score(rows: Union[PathOrText, Iterable[dict]], *, jobs: int = 0, time: bool = True,
          progress: Progress = "auto", base: Optional[PathOrText] = None,
          max_ticks: int = 10000, max_states: int = 1 << 32, memo_mb: int = 256,
          lint: bool = True, single_initial_state: bool = False) -> ScoreResult:
    """`btcheck score DATASET`: every row linted and simulated, one record each."""
    return Scorer(max_ticks=max_ticks, max_states=max_states, memo_mb=memo_mb, lint=lint,
                  single_initial_state=single_initial_state).score(
                      rows, jobs=jobs, time=time, progress=progress, base=base)
