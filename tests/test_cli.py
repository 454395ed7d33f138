"""The command line (what `make run` shows)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from gearspace.__main__ import main
from tests.helpers import EXAMPLES, document, gear, shaft


def test_model_prints_coordinates_and_matrices(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["model", str(EXAMPLES / "paper_fig3.json")]) == 0
    out = capsys.readouterr().out
    assert "coordinates q  = [w1, w4, w5, fs]   (n_q = 4)" in out
    assert "z_pR + z_pS" in out  # symbolic J_x
    assert "-0.31707" in out  # numeric J_x: -13/41


def test_model_prints_the_compact_form_with_its_definitions(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["model", str(EXAMPLES / "paper_fig3.json"), "--matrix", "A"]) == 0
    out = capsys.readouterr().out
    assert "Delta_1 = J_1*z_is**2 + J_2*z_ip**2" in out
    assert "det M_q = Delta_1/z_is**2" in out
    assert "Δ₁" in out  # A is printed over the names
    assert main(["model", str(EXAMPLES / "paper_fig3.json"), "--matrix", "A", "--expanded"]) == 0
    out = capsys.readouterr().out
    assert "Delta" not in out and "Δ" not in out


def test_model_json(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["model", str(EXAMPLES / "simple_planetary.json"), "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["dof"] == 1 and data["matrices"]["A"]["numeric"] is not None
    assert data["symbolic_form"] == "compact"


def test_validate_reports_problems_and_exit_code(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    broken = tmp_path / "broken.json"
    broken.write_text(json.dumps(document(shaft("a"), gear("g", "a", "nowhere", 10, 20))))
    assert main(["validate", str(broken)]) == 1
    assert "unknown_shaft [g]" in capsys.readouterr().out
    assert main(["validate", str(EXAMPLES / "ravigneaux.json")]) == 0
    assert "valid" in capsys.readouterr().out
    assert main(["model", str(broken)]) == 1


def test_modes_prints_the_shift_table(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["modes", str(EXAMPLES / "eight_speed_automatic.json")]) == 0
    out = capsys.readouterr().out
    assert "1      ●  ●  ●  ·  ·    1  gear          4.6957  1.500 to 2 (single-element)" in out
    assert "R      ●  ●  ·  ●  ·    1  gear         -3.2968" in out
    assert "spread 7.043" in out
    assert main(["modes", str(EXAMPLES / "eight_speed_automatic.json"), "--enumerate", "--json"]) == 0
    assert len(json.loads(capsys.readouterr().out)["modes"]) == 32
    assert main(["modes", str(EXAMPLES / "paper_fig3.json")]) == 1
    assert "needs the input and the output shaft" in capsys.readouterr().out
    assert main(["modes", str(EXAMPLES / "paper_fig3.json"), "--input", "w1", "--output", "w4"]) == 0
    assert "multi_dof" in capsys.readouterr().out  # the differential: the other wheel's torque reacts


def test_shift_table_prints_the_gears_and_modes_is_its_first_name(capsys: pytest.CaptureFixture[str]) -> None:
    eight_speed = str(EXAMPLES / "eight_speed_automatic.json")
    assert main(["shift-table", eight_speed]) == 0
    table = capsys.readouterr().out
    assert table.splitlines()[1].startswith("gear   1  2  3  4  5  dof  status")
    assert "1      ●  ●  ●  ·  ·    1  gear          4.6957  1.500 to 2 (single-element)" in table
    assert main(["modes", eight_speed]) == 0
    assert capsys.readouterr().out == table
    assert main(["shift-table", eight_speed, "--enumerate", "--json"]) == 0
    gears = json.loads(capsys.readouterr().out)
    assert main(["modes", eight_speed, "--enumerate", "--json"]) == 0
    modes = json.loads(capsys.readouterr().out)
    assert list(gears)[4] == "gears" and list(modes)[4] == "modes" and "modes" not in gears
    assert modes["modes"] == gears["gears"] and len(gears["gears"]) == 32
    assert {k: v for k, v in modes.items() if k != "modes"} == {k: v for k, v in gears.items() if k != "gears"}
    with pytest.raises(SystemExit):
        main(["modes", "--help"])
    assert 'first name of shift-table, kept: the same analysis; its --json has the rows under "modes"' in " ".join(
        capsys.readouterr().out.split()
    )


def test_study_writes_every_point_and_shows_its_progress(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    import pandas as pd

    from gearspace.study import study

    paper = str(EXAMPLES / "paper_fig3.json")
    out = tmp_path / "k.parquet"
    args = ["study", paper, "--vary", "k=2500:10000:5:log", "--vary", "J_1=0.1,0.2", "--executor", "serial"]
    assert main([*args, "--out", str(out)]) == 0
    err = capsys.readouterr().err
    assert "10/10 points" in err and "10 points to" in err  # the bar's last state, then the summary
    frame = pd.read_parquet(out)
    expected = study(paper, ["k=2500:10000:5:log", "J_1=0.1,0.2"], executor="serial").to_dataframe()
    assert list(frame.columns) == list(expected.columns) and len(frame) == 10
    assert frame["mode_3_hz"].tolist() == expected["mode_3_hz"].tolist()
    # CSV, with a DC gain, quietly
    csv = tmp_path / "k.csv"
    dc = ["--output", "modes", "--output", "dc_gain=T_engine:n_wheel_L", "-q", "--out", str(csv)]
    assert main([*args, *dc]) == 0
    assert capsys.readouterr().err == ""
    assert any(c.startswith("dc_gain_") for c in pd.read_csv(csv).columns)


def test_study_refuses_bad_input_by_name(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    paper = str(EXAMPLES / "paper_fig3.json")
    assert main(["study", paper, "--vary", "k=0:1:3:log", "-q"]) == 1
    assert "vary[0].start" in capsys.readouterr().err
    assert main(["study", paper, "--vary", "nothing=1,2", "-q"]) == 1
    assert "nothing" in capsys.readouterr().err
    assert main(["study", paper, "--vary", "k=1,2", "--out", str(tmp_path / "x.xlsx")]) == 1
    assert ".csv or .parquet" in capsys.readouterr().err
