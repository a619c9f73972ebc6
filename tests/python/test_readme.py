"""The README's two set-up commands are the ones CI and the example tests use."""
import re
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


def readme_commands():
    text = (REPO / "README.md").read_text()
    section = text.split("## Two commands", 1)[1].split("\n## ", 1)[0]
    block = re.search(r"```sh\n(.*?)```", section, re.S).group(1)
    return [line.split("#", 1)[0].strip() for line in block.splitlines() if line.split("#", 1)[0].strip()]


def test_readme_has_exactly_two_commands():
    assert readme_commands() == ["./run.sh", "./test.sh"]


def test_ci_runs_the_readme_test_command():
    ci = [l.strip() for l in (REPO / ".ci/run").read_text().splitlines() if l.strip() and not l.startswith("#")]
    assert "./test.sh" in ci, ci


def test_main_job_command_runs_the_tested_example():
    run_sh = (REPO / "run.sh").read_text()
    assert "examples/wuhan_kaifeng/run.py" in run_sh
    tests = (REPO / "tests/python/test_examples.py").read_text()
    assert "wuhan_kaifeng" in tests


def test_scripts_are_executable():
    for f in ("run.sh", "test.sh", ".ci/run"):
        assert (REPO / f).stat().st_mode & 0o111, f
