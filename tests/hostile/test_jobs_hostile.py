"""Hostile or careless bake-many job files (issue S): a job-level error names the file, the
[[asset]] table and the field in one line, before anything is baked; a field of the wrong type
(a TOML date included) fails its entry by name and summary.json is still written, as JSON; the
duplicate check is linear; the final message is bounded."""

import json
import time

import pytest
from cgaprt.cli import bake_many
from conftest import cli_process


def _one_line_refusal(r, *words):
    lines = r.stderr.strip().splitlines()
    assert r.returncode != 0 and "Traceback" not in r.stderr, r.stderr
    assert len(lines) == 1 and lines[0].startswith("cgaprt bake-many: error: "), r.stderr
    for w in words:
        assert w in lines[0], lines[0]


@pytest.mark.parametrize(
    "text, words",
    [
        ('[[asset]]\nmesh = "builtin:sphere"\n[[asset]]\nmesh = ""\n', ["[[asset]] 2 mesh: empty"]),
        ('[[asset]]\nmesh = "   "\n', ["[[asset]] 1 mesh: empty"]),
        ("[[asset]]\nmesh = 1979-05-27\n", ["[[asset]] 1 needs mesh", "1979-05-27"]),
        ('[[asset]]\nmesh = ".ply"\n', ["[[asset]] 1 mesh: '.ply'", 'add name = "..."']),
        ('[[asset]]\nmesh = "a.ply"\nwhen = 1979-05-27\n', ["[[asset]] 1", "['when']"]),
    ],
)
def test_job_level_errors_name_the_file_table_and_field(tmp_path, text, words):
    job = tmp_path / "jobs.toml"
    job.write_text(text)
    t0 = time.monotonic()
    r = cli_process("bake-many", job, "-o", tmp_path / "out", "--no-progress")
    assert time.monotonic() - t0 < 30
    _one_line_refusal(r, "jobs.toml", *words)
    assert "name:" not in r.stderr  # not blamed on a name the user never set
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize(
    "field, value, shown",
    [
        ("samples", "1979-05-27", "1979-05-27 (a TOML date)"),
        ("seed", "07:32:00", "07:32:00 (a TOML time)"),
        ("bands", "1979-05-27T07:32:00Z", "1979-05-27T07:32:00+00:00 (a TOML datetime)"),
        ("albedo", "nan", "nan"),
        ("albedo", "inf", "inf"),
    ],
)
def test_dates_and_non_finite_values_fail_their_entry_and_summary_is_json(
    tmp_path, field, value, shown
):
    job = tmp_path / "jobs.toml"
    job.write_text(f'[[asset]]\nname = "x"\nmesh = "builtin:sphere"\n{field} = {value}\n')
    out = tmp_path / "out"
    r = cli_process("bake-many", job, "-o", out, "--no-progress")
    _one_line_refusal(r, "1 of 1 entries failed: x:", f"{field}:", shown)
    summary = json.loads(
        (out / "summary.json").read_text(),
        parse_constant=lambda c: pytest.fail(f"summary.json holds {c}"),
    )
    (entry,) = summary["entries"]
    assert entry["status"] == "error" and field in entry["error"]
    assert isinstance(entry[field], (str, int, float))
    assert sorted(p.name for p in out.iterdir()) == ["summary.json"]  # no transfer


def test_the_duplicate_check_is_linear_and_its_message_bounded(tmp_path):
    job = tmp_path / "jobs.toml"
    job.write_text("".join(f'[[asset]]\nmesh = "m{i % 15000}.ply"\n' for i in range(30000)))
    t0 = time.monotonic()
    with pytest.raises(ValueError, match=r"repeated: \['m0', .*\] and 14995 more") as info:
        bake_many.load_job(job)
    assert time.monotonic() - t0 < 5  # was 22 s (quadratic)
    assert len(str(info.value)) < 500
    job.write_text("".join(f'[[asset]]\nmesh = "m{i}.ply"\n' for i in range(30000)))
    t0 = time.monotonic()
    assert len(bake_many.load_job(job)) == 30000
    assert time.monotonic() - t0 < 5


def test_many_failures_make_one_bounded_line(tmp_path):
    job = tmp_path / "jobs.toml"
    job.write_text(
        "".join(
            f'[[asset]]\nname = "e{i}"\nmesh = "builtin:sphere"\nbands = 0\n' for i in range(3000)
        )
    )
    out = tmp_path / "out"
    summary = bake_many.run(job, out, progress=False)
    message = bake_many.failure_message(summary)
    assert message.startswith("3000 of 3000 entries failed: e0: bands: must be between 1 and")
    assert message.endswith("; and 2995 more (see summary.json)") and len(message) < 1000
    assert "\n" not in message
    assert json.loads((out / "summary.json").read_text())["failed"] == 3000
    r = cli_process("bake-many", job, "-o", tmp_path / "cli", "--no-progress")  # what the user sees
    assert r.returncode == 1 and r.stderr.strip().endswith("; and 2995 more (see summary.json)")
    assert len(r.stderr) < 1000 and len(r.stderr.strip().splitlines()) == 1, r.stderr[:300]


def test_an_entry_error_is_at_most_300_characters(tmp_path):
    job = tmp_path / "jobs.toml"
    job.write_text(f'[[asset]]\nname = "x"\nmesh = "{"a" * 5000}.ply"\n')
    out = tmp_path / "out"
    summary = bake_many.run(job, out, progress=False)
    (entry,) = summary["entries"]
    assert entry["status"] == "error" and len(entry["error"]) <= 300
