"""The README and the docs pages say what is true: every Python snippet runs as written and
prints what its comments say, the C++ snippets are the compiled examples, every page the README
links exists, and the performance table is the one `make bench` wrote."""

import importlib.util
import re
from pathlib import Path

import pytest
from robot_support import HAVE_DATA, HAVE_MUJOCO, HAVE_ROBOTS

ROOT = Path(__file__).resolve().parents[2]
README = ROOT / "README.md"
DOCS = ROOT / "docs"
SUMMARY = DOCS / "performance" / "summary.md"
PAGES = [README] + sorted(p for p in DOCS.glob("*.md"))


def _snippets():
    for page in PAGES:
        for i, block in enumerate(re.findall(r"```python\n(.*?)```", page.read_text(), re.S)):
            yield pytest.param(block, id=f"{page.relative_to(ROOT)}[{i}]")


def _printed_comments(block: str):
    """The comment of every print(...) line, in order: what that line prints must begin it."""
    return [m.group(1) for m in re.finditer(r"^\s*print\(.*\)\s+# (.+)$", block, re.M)]


@pytest.mark.parametrize("block", list(_snippets()))
def test_snippet_runs_and_prints_what_it_says(block, capsys, tmp_path, monkeypatch):
    if ("robots." in block or "RobotArm" in block) and not (HAVE_ROBOTS and HAVE_DATA):
        pytest.skip("needs RobotArm and example-robot-data: pip install \".[robots]\"")
    if "mujoco." in block and not HAVE_MUJOCO:
        pytest.skip("needs MujocoArm: pip install \".[mujoco]\"")
    if "gymnasium" in block or "neurocore.gym" in block:
        pytest.importorskip("gymnasium", reason="needs Gymnasium: pip install \".[gym]\"")
    monkeypatch.chdir(tmp_path)  # snippets save figures and scenario files
    exec(compile(block, "snippet", "exec"), {})  # noqa: S102
    printed = capsys.readouterr().out.splitlines()
    comments = _printed_comments(block)
    assert len(printed) == len(comments), (printed, comments)
    for out, comment in zip(printed, comments):
        assert comment.startswith(out), f"prints {out!r}, its comment says {comment!r}"


def test_the_quick_start_does_what_it_says(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    block = re.findall(r"```python\n(.*?)```", README.read_text(), re.S)[0]
    namespace = {}
    exec(compile(block, "README.md", "exec"), namespace)  # noqa: S102
    r = namespace["r"]
    assert r.scenario.controller.identifier.leakage == 0.01 and r.scenario.controller.k == 20.0
    assert r.q.shape[1:] == (2,) and r.W.shape[1:] == (2, 2)
    assert (tmp_path / "hybrid.png").exists()


def _cpp_blocks():
    for page in PAGES:
        yield from re.findall(r"```cpp\n// (examples/\S+)\n(.*?)```", page.read_text(), re.S)


def test_cpp_snippets_are_the_compiled_examples():
    # the pages quote examples/*.cpp, which the C++ build compiles
    blocks = list(_cpp_blocks())
    assert {name for name, _ in blocks} >= {"examples/minimal_loop.cpp",
                                            "examples/simulate_6dof.cpp"}
    for name, body in blocks:
        assert body == (ROOT / name).read_text().split("\n", 1)[1], name


def test_readme_is_a_short_product_page_whose_links_exist():
    text = README.read_text()
    assert len(text.splitlines()) <= 250
    for target in re.findall(r"\]\(([^)#]+)(?:#[^)]*)?\)", text):
        if not target.startswith(("http://", "https://", "out/")):
            assert (ROOT / target).exists(), target
    for phrase in ("measured before", "before/after", "predates", "measured by"):
        assert phrase not in text.lower(), phrase


def test_the_figure_the_readme_names_is_one_make_demo_writes_and_no_image_is_broken():
    # out/ is not in the repository: the README names the figure and where it is written,
    # and shows no image from there (it would be broken until make demo had run)
    from neurocore import reproduce_figures

    text = README.read_text()
    assert not re.findall(r"!\[[^\]]*\]\(out/", text)
    figure = re.search(r"`out/(fig6_[^`]+)`", text).group(1)
    assert f'"{figure}"' in Path(reproduce_figures.__file__).read_text()
    assert "[gallery](docs/gallery.md)" in text


def _tables(text: str):
    """Every markdown table of a text, as lists of row lines."""
    tables, current = [], []
    for line in text.splitlines() + [""]:
        if line.startswith("|"):
            current.append(line)
        elif current:
            tables.append(current)
            current = []
    return tables


def _section(text: str, heading: str):
    return text.split(heading, 1)[1].split("\n## ", 1)[0]


def test_the_readme_performance_table_is_the_benchmark_summary():
    # make bench writes both; the README shows the summary's machine, load and headline table
    readme = README.read_text()
    shown = readme.split("<!-- performance:", 1)[1].split("<!-- end performance -->", 1)[0]
    summary = SUMMARY.read_text()
    headline = _tables(_section(summary, "## Headline"))[0]
    assert _tables(shown)[0] == headline
    for key in ("- machine:", "- load average"):
        line = next(x for x in summary.splitlines() if x.startswith(key))
        assert line in shown.splitlines(), key


def test_the_docs_performance_page_includes_the_summary():
    page = (DOCS / "performance.md").read_text()
    assert "```{include} performance/summary.md" in page


def _number(cell: str) -> float:
    return float(cell.replace(",", "").split()[0])


def test_every_verdict_of_the_summary_follows_from_its_numbers():
    # written by bench/run_all.py: a verdict is "met" exactly when the median is within the
    # target, which bench/run_all.py states once (TARGETS)
    spec = importlib.util.spec_from_file_location("run_all", ROOT / "bench" / "run_all.py")
    run_all = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(run_all)
    text = SUMMARY.read_text()
    assert "load average" in text and "compiler" in text and "machine" in text
    verdicts = 0
    for table in _tables(text):
        header = [c.strip() for c in table[0].strip("|").split("|")]
        if "verdict" not in header or "target" not in header:
            continue
        value_col = "p99.9" if "p99.9" in header else "median"
        for line in table[2:]:
            cells = [c.strip() for c in line.strip("|").split("|")]
            target, verdict = cells[header.index("target")], cells[header.index("verdict")]
            if not target:
                assert verdict == "", line
                continue
            limit = _number(target.split("≤", 1)[1])
            assert limit in run_all.TARGETS.values(), line
            value = _number(cells[header.index(value_col)])
            if value != limit:  # shown rounded: equal to the target, either verdict is right
                assert verdict == ("met" if value < limit else "**missed**"), line
            verdicts += 1
    assert verdicts >= 5


STUDIES = DOCS / "performance" / "studies.md"


def test_every_verdict_of_the_study_timing_follows_from_its_ratio():
    # written by bench/study_speed.py (make bench-studies): a row with a target is "met"
    # exactly when its old / new ratio reaches the target the script states once (TARGET), and
    # the ratio is the two medians' (shown to one decimal)
    spec = importlib.util.spec_from_file_location("study_speed", ROOT / "bench" / "study_speed.py")
    study_speed = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(study_speed)
    assert "```{include} performance/studies.md" in (DOCS / "performance.md").read_text()
    text = STUDIES.read_text()
    assert "load average" in text and "machine" in text and "b59406b" in text
    table = _tables(text)[0]
    header = [c.strip() for c in table[0].strip("|").split("|")]
    assert header == ["what", "old", "new", "old / new", "target", "verdict"]
    judged = 0
    for line in table[2:]:
        cells = dict(zip(header, (c.strip() for c in line.strip("|").split("|"))))
        ratio = _number(cells["old / new"])
        old, new = _number(cells["old"]), _number(cells["new"])
        assert abs(old / new - ratio) <= 0.05 * ratio, line  # the shown medians' rounding
        if not cells["target"]:
            assert cells["verdict"] == "not judged", line
            continue
        assert _number(cells["target"].split("≥", 1)[1]) == study_speed.TARGET, line
        if ratio != study_speed.TARGET:  # shown rounded: at the target, either is right
            assert cells["verdict"] == ("met" if ratio > study_speed.TARGET else "**missed**")
        judged += 1
    assert judged == 2  # the robots study and the benchmark's like-for-like set


def test_the_docs_claims_table_is_what_reproduce_measures():
    """Every verdict of `neurocore reproduce` stands in docs/paper.md as report.md prints it: a
    table row whose cells are the claim, what it measures, its value (with the digits that
    separate it from the threshold), what it needs and the verdict. The runs are the
    reproduction's own, shared with test_claims and test_reproduce."""
    from reproduction_runs import all_runs

    from neurocore import reproduce

    page = (DOCS / "paper.md").read_text()
    rows = {cells[0]: cells for cells in (
        [c.strip() for c in line.strip("|").split("|")]
        for line in page.splitlines() if line.startswith("| "))}
    cell = {"yes": "yes", "no": "**no**", "not shown": "**not shown**"}
    for c in reproduce.verdicts(all_runs()):
        v = c.verdict
        assert v.claim in rows, v.claim
        cells = rows[v.claim]
        assert cells[2] == v.value_text, (v.claim, cells[2])
        assert cells[4] == cell[v.outcome], v.claim


BENCHMARK = DOCS / "benchmark" / "summary.md"


def test_the_readme_benchmark_block_is_the_headline_of_the_benchmark_summary():
    # `neurocore study benchmark` writes benchmark_summary.md; docs/benchmark/summary.md is its
    # tracked copy, and the README shows its generated headline between the markers
    from neurocore.studies import benchmark

    readme = README.read_text()
    shown = readme.split(benchmark.README_START, 1)[1].split("\n", 1)[1]
    shown = shown.split(benchmark.README_END, 1)[0]
    assert shown == benchmark.readme_headline(BENCHMARK.read_text())
    assert "(docs/benchmark/summary.md)" in shown and len(shown.splitlines()) <= 6
    summary = BENCHMARK.read_text()
    rows = _tables(summary)[0][2:]
    wins = re.search(r"of (\d+) arm and condition rows: (.*)", shown)
    assert int(wins.group(1)) == len(rows)
    # the counts of the headline add up to the rows (each row has one bold cell)
    assert sum(int(n) for n in re.findall(r" in (\d+)", wins.group(2))) == len(rows) == \
        sum(row.count("**") // 2 for row in rows)


def test_the_tracked_benchmark_summary_is_a_study_output():
    # what the study writes, not typed: its machine and time lines, one table row per arm and
    # condition, and the reading's sentence about PD + gravity with an exact model
    from neurocore.studies import benchmark

    text = BENCHMARK.read_text()
    assert text.startswith("- machine: ") and "\n- time: " in text
    arms = [a for a in benchmark.ARM_NAMES if f"| {a} " in text]
    assert "two_link" in arms
    rows = [x for x in text.splitlines() if x.startswith("| ") and x.split("|")[1].strip()
            in arms]
    assert len(rows) == len(arms) * (len(benchmark.CONDITIONS) + len(benchmark.TORQUE_USE))
    assert text.count("With an exact model") == len(arms)


def test_every_python_fence_is_one_the_snippet_tests_run():
    # a ```py (or python3, pycon) fence would escape test_snippet_runs_and_prints_what_it_says
    for page in PAGES:
        fences = re.findall(r"^```(\w+)\s*$", page.read_text(), re.M)
        assert not [f for f in fences if f.lower().startswith("py") and f != "python"], page


#: pages whose snippets still use the private neurocore._core (not this page's change)
PRIVATE_CORE_LEFT = {"docs/baselines.md"}


def test_snippets_use_the_public_api_not_the_private_core():
    for page in PAGES:
        name = str(page.relative_to(ROOT))
        for block in re.findall(r"```python\n(.*?)```", page.read_text(), re.S):
            if name not in PRIVATE_CORE_LEFT:
                assert "_core" not in block, name


def test_the_mujoco_page_installs_what_its_snippets_need():
    # its snippets load the UR5, whose URDF comes with the robots extra
    page = (DOCS / "mujoco.md").read_text()
    python = "".join(re.findall(r"```python\n(.*?)```", page, re.S))
    assert 'robots.load("ur5", engine="mujoco")' in python
    install = re.findall(r"```sh\n(.*?)```", page, re.S)[0].splitlines()[0]
    assert install.startswith('pip install ".[robots,mujoco]"'), install
    # the tick-by-tick section is a whole snippet: MuJoCo's loop and nc.simulate compared
    loop = page.split("## Your own MuJoCo loop", 1)[1].split("\n## ", 1)[0]
    (block,) = re.findall(r"```python\n(.*?)```", loop, re.S)
    assert "import mujoco" in block and "mujoco.mj_step(model, data)" in block
    assert "nc.simulate(scenario)" in block and "# 0 rad" in block


def test_readme_is_ordered_as_a_product_page():
    text = README.read_text()
    order = ["## Installing", "## Quick start: the paper's experiment (`pip install .`)",
             '## Quick start: a UR5 from its URDF (`pip install ".[robots]"`)',
             '## Quick start: a robot simulated by MuJoCo (`pip install ".[mujoco]"`)',
             "## The command line", "## Does it beat what engineers use?", "## Citing"]
    places = [text.index(heading) for heading in order]
    assert places == sorted(places)
    install = text.split("## Installing", 1)[1].split("\n## ", 1)[0]
    assert "python3 -m venv" in install and "externally-managed-environment" in install
    assert "pip install -v" in install and "6 minutes of CPU on a 2-core machine" in install
    assert "make wheel" in install
    cli = text.split("## The command line", 1)[1].split("\n## ", 1)[0]
    assert "neurocore reproduce" in cli and "neurocore simulate" in cli
    assert "examples/python/" in cli


def test_the_readme_test_extra_line_lists_the_test_extra():
    try:
        import tomllib
    except ModuleNotFoundError:  # Python < 3.11
        import tomli as tomllib

    extra = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"][
        "optional-dependencies"]["test"]
    line = next(x for x in README.read_text().splitlines() if 'pip install ".[test]"' in x)
    names = [re.split(r"[<>=\[]", r)[0] for r in extra]
    shown = {"scipy": "SciPy", "hypothesis": "Hypothesis"}
    for name in names:
        assert shown.get(name, name) in line, (name, line)


def test_the_citation_file_is_cff_1_2_and_cites_the_paper_by_title_only():
    yaml = pytest.importorskip("yaml")
    data = yaml.safe_load((ROOT / "CITATION.cff").read_text())
    assert data["cff-version"] == "1.2.0" and data["type"] == "software"
    assert data["authors"] == [{"name": "the neurocore developers"}]
    assert {"message", "title", "authors"} <= set(data)
    # nothing invented: no URL, DOI or repository, and the version is the package's
    assert not {"url", "doi", "repository", "repository-code", "identifiers"} & set(data)
    try:
        import tomllib
    except ModuleNotFoundError:  # Python < 3.11
        import tomli as tomllib
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert data["version"] == project["version"] and data["license"] == project["license"]
    title = "Neural Adaptive Control of Two-Link Manipulator with Sliding Mode Compensation"
    assert title in " ".join(data["message"].split())
    citing = README.read_text().split("## Citing", 1)[1]
    assert title in " ".join(citing.split()) and "cannot be confirmed" in citing
    assert "[CITATION.cff](CITATION.cff)" in citing
