"""The package's calls against fixtures with known outcomes: loading once, simulating trees and
Code-BT code, errors with their locations, lint, convert, check, the GIL."""

import pathlib
import threading
import time

import pytest

import btcheck

KITCHEN = "fixtures/sim/kitchen"


@pytest.fixture(scope="module")
def kitchen():
    domain = btcheck.load_domain(f"{KITCHEN}/domain.pddl")
    return domain, btcheck.load_task(domain, f"{KITCHEN}/task.pddl")


def test_simulate_bad_logic_in_one_of_two_states(kitchen):
    _, task = kitchen
    result = btcheck.simulate(f"{KITCHEN}/bad_logic.xml", task=task, vary=["(door-open)"])
    assert result.simulated
    assert result.verdict == "bad_logic"
    assert result.counts == {"good": 1, "bad_logic": 1, "unreachable": 0, "stuck": 0}
    assert result.initial_states == 2
    [cx] = result.counterexamples
    assert cx.verdict == "bad_logic"
    assert cx.initial_state == {"(door-open)": False}
    assert cx.trace, "a counterexample has its ticks"
    assert cx.failing_node["line"] > 0
    assert len(result.coverage) > 0 and all("ticked" in node for node in result.coverage)
    assert "bad_logic" in result.text()


def test_good_tree_and_reused_task(kitchen):
    domain, task = kitchen
    for _ in range(3):  # the same Task object, many calls: nothing is reloaded
        result = btcheck.simulate(f"{KITCHEN}/good.xml", task=task, vary=["(door-open)"])
        assert result.verdict == "good"
        assert result.counts["good"] == 2
    assert task.domain_name == domain.name


def test_paths_for_domain_and_task():
    result = btcheck.simulate(pathlib.Path(KITCHEN) / "good.xml", f"{KITCHEN}/domain.pddl",
                              f"{KITCHEN}/task.pddl")
    assert result.verdict == "good"
    assert result.counts == {"good": 1, "bad_logic": 0, "unreachable": 0, "stuck": 0}


def test_tree_as_text(kitchen):
    _, task = kitchen
    xml = pathlib.Path(f"{KITCHEN}/good.xml").read_text()
    result = btcheck.simulate(xml, task=task, name="mine.xml")
    assert result.verdict == "good"
    assert result.to_dict()["tree"] == "mine.xml"


def test_domain_from_text():
    text = pathlib.Path(f"{KITCHEN}/domain.pddl").read_text()
    domain = btcheck.load_domain(text, name="kitchen.pddl")
    task = btcheck.load_task(domain, f"{KITCHEN}/task.pddl")
    assert btcheck.simulate(f"{KITCHEN}/good.xml", task=task).verdict == "good"


def test_input_error_has_file_line_column(tmp_path, kitchen):
    _, task = kitchen
    bad = tmp_path / "broken.xml"
    bad.write_text('<root BTCPP_format="4">\n  <BehaviorTree ID="Main">\n    <Sequence>\n'
                   '      <NoSuchNode/>\n    </Sequence>\n  </BehaviorTree>\n</root>\n')
    with pytest.raises(btcheck.InputError) as caught:
        btcheck.simulate(bad, task=task)
    error = caught.value
    assert error.file == str(bad)
    assert (error.line, error.column) == (4, 7)
    assert "NoSuchNode" in error.message
    assert str(error).startswith(f"{bad}:4:7: ")
    assert isinstance(error, ValueError)


def test_missing_domain_is_input_error():
    with pytest.raises(btcheck.InputError) as caught:
        btcheck.load_domain("no/such/domain.pddl")
    assert caught.value.file == "no/such/domain.pddl"


def _libpythons():
    return sorted({line.split()[-1] for line in pathlib.Path("/proc/self/maps").read_text()
                   .splitlines() if "libpython" in line})


def test_code_bt_in_process_uses_the_host_interpreter():
    """Code-BT code is parsed by this interpreter: no libpython is opened beside it."""
    door = "fixtures/sim/door"
    task = btcheck.load_task(door + "/domain.json", door + "/task.json")
    before = _libpythons()
    result = btcheck.simulate("fixtures/score/enter.py", task=task)
    assert result.stage == "simulate"
    assert result.verdict == "good"
    assert result.counts == {"good": 2, "bad_logic": 0, "unreachable": 0, "stuck": 0}
    # Code given as text, with a rule broken: found by the linter, not simulated.
    bad = btcheck.simulate('def enter():\n    """Go in."""\n    if fly_through():\n'
                           '        return True\n    else:\n        return False\n', task=task,
                           name="enter.py")
    assert not bad.simulated
    assert bad.verdict == "lint_error"
    assert [f.code for f in bad.findings if f.severity == "error"]
    assert _libpythons() == before


def test_code_bt_parsed_from_threads():
    """Rows scored on several threads each take the host interpreter's lock to parse."""
    rows = [{"id": f"r{i}", "code": "fixtures/score/enter.py", "domain": "fixtures/sim/door/domain.json",
             "task": "fixtures/sim/door/task.json"} for i in range(8)]
    result = btcheck.score(rows, jobs=4, time=False, progress=False)
    assert [r.verdict for r in result.records] == ["good"] * 8


def test_lint_finds_with_fix():
    result = btcheck.lint("fixtures/verify/BT002_bad.xml")
    codes = [f.code for f in result]
    assert "BT002" in codes
    assert all(f["filename"] == "fixtures/verify/BT002_bad.xml" for f in result)
    assert btcheck.lint("fixtures/verify/BT002_good.xml", ignore=["BT031"]).errors == []


def test_convert_tree_to_code_and_back(kitchen):
    domain, task = kitchen
    code = btcheck.convert(f"{KITCHEN}/good.xml", domain)
    assert code.startswith("def ") or "def " in code
    xml = btcheck.convert(code, domain, name="good.py")
    assert xml.lstrip().startswith("<")
    assert btcheck.simulate(xml, task=task).verdict == "good"


def test_convert_refuses_broken_code(kitchen):
    domain, _ = kitchen
    with pytest.raises(btcheck.ConversionError) as caught:
        btcheck.convert("def main():\n    no_such_api()\n", domain, name="bad.py")
    assert caught.value.findings


def test_check_answer_text(kitchen):
    _, task = kitchen
    report = btcheck.check("def main(:\n", task=task, name="answer.py")
    assert report.stage == "syntax"
    assert report.verdict == "lint_error"
    assert report.simulation is None
    assert report.feedback


def test_gil_released_while_simulating():
    """Another Python thread keeps running while the library simulates: the largest gap between
    its steps stays far below the length of the call (with the lock held, one gap would span
    the whole call)."""
    task = btcheck.load_task("fixtures/sim/deep/domain.json", "fixtures/sim/deep/task.json")
    # 2^18 runs without memoising: a call of a few hundred milliseconds.
    tree = ('<root BTCPP_format="4" main_tree_to_execute="Main"><BehaviorTree ID="Main">'
            '<Repeat num_cycles="18"><ForceSuccess><try/></ForceSuccess></Repeat>'
            '</BehaviorTree></root>')
    steps = []
    stop = threading.Event()

    def step():
        while not stop.is_set():
            steps.append(time.perf_counter())
            time.sleep(0.001)

    other = threading.Thread(target=step)
    other.start()
    try:
        time.sleep(0.02)
        start = time.perf_counter()
        result = btcheck.simulate(tree, task=task, threads=1, memoize=False)
        end = time.perf_counter()
    finally:
        stop.set()
        other.join()
    assert result.verdict == "unreachable"
    during = [t for t in steps if start <= t <= end]
    assert end - start > 0.1, "the call is too short to tell"
    gaps = [b - a for a, b in zip([start] + during, during + [end])]
    assert max(gaps) < (end - start) / 2


def test_blank_domain_text_is_input_error():
    with pytest.raises(btcheck.InputError) as caught:
        btcheck.load_domain("  \n", name="blank.pddl")
    assert caught.value.file == "blank.pddl"


def test_path_object_is_always_a_path(tmp_path):
    odd = tmp_path / "(domain).pddl"
    odd.write_text(pathlib.Path(f"{KITCHEN}/domain.pddl").read_text())
    domain = btcheck.load_domain(odd)
    assert domain.file == str(odd)
