"""Fitting measured eps(g): synthetic data made by direct integration (a second route to the certified evaluator the
fit uses) with a known damping plus seeded noise.
"""

import json
import math

import numpy as np
import pytest

from derivation.applications.fitting import Data, fit, fit_all, parse_data
from derivation.arbiter.integration import collide
from derivation.model import model_from

RHO, A_TRUE = 1e10, 3e-6
G = np.geomspace(0.05, 5.0, 20)


@pytest.fixture(scope="module")
def truth():
    return np.array([collide(float(g), A_TRUE, RHO)[0] for g in G])


def _data(eps, sigma=None):
    return Data(G, np.asarray(eps), None if sigma is None else np.full(len(G), sigma), list(range(2, 22)), "t")


def test_noise_free_recovery(truth):
    r = fit(_data(truth), RHO)
    assert abs(r.value / A_TRUE - 1) < 1e-9 and r.chi2_reduced < 1e-20


@pytest.mark.parametrize("sigma_given", [True, False])
def test_recovery_within_uncertainty(truth, sigma_given):
    rng = np.random.default_rng(7)
    eps = truth + rng.normal(0, 0.004, len(G))
    r = fit(_data(eps, 0.004 if sigma_given else None), RHO)
    assert abs(r.value - A_TRUE) < 3 * r.std
    assert 0.3 < r.chi2_reduced / (1 if sigma_given else 0.004**2) < 2.5


@pytest.mark.slow
def test_coverage_over_200_seeds(truth):
    # the stated standard uncertainty must cover the truth in about 68 % of repeated experiments
    hits = {True: 0, False: 0}
    for seed in range(200):
        rng = np.random.default_rng(1000 + seed)
        eps = truth + rng.normal(0, 0.005, len(G))
        for given in (True, False):
            r = fit(_data(eps, 0.005 if given else None), RHO)
            hits[given] += abs(r.value - A_TRUE) < r.std
    for given in (True, False):
        assert 0.60 <= hits[given] / 200 <= 0.76, (given, hits[given])


def test_ranking_picks_the_generating_model():
    # Hertz with a linear dashpot: eps depends on g in the opposite direction from the viscoelastic law
    k, c = RHO, 150.0
    eps = np.array([collide(float(g), c, k, criterion="force", model=model_from("hertz-dashpot"))[0] for g in G])
    rng = np.random.default_rng(11)
    data = _data(eps + rng.normal(0, 0.002, len(G)), 0.002)
    fits, _ = fit_all(data, k)
    assert fits[0].model.name == "hertz-dashpot"
    assert abs(fits[0].value / c - 1) < 5 * fits[0].std / c
    assert all(r.delta_aic > 10 for r in fits if r.model.name != "hertz-dashpot")


def test_g_independent_models_cannot_be_told_apart(truth):
    fits, _ = fit_all(_data(np.full(len(G), 0.8), 0.01), RHO)
    flat = [r for r in fits if r.model.name in ("tsuji", model_from("linear"))]
    assert all(r.indistinguishable for r in flat)


BAD = [
    ("", "empty"),
    ("# only a comment\n", "empty"),
    ("g,eps\n", "no data points"),
    ("g,x\n1,0.5\n", "line 1: the header must name"),
    ("g,eps,g\n1,0.5,1\n", "line 1: column 'g' appears twice"),
    ("g,eps\n1,0.5\n2,abc\n", "line 3: column 'eps' is not a number"),
    ("g,eps\n1,1.5\n", "line 2: eps must be in (0, 1]"),
    ("g,eps\n0,0.5\n", "line 2: g must be positive"),
    ("g,eps\n-1,0.5\n", "line 2: g must be positive"),
    ("g,eps\n1,nan\n", "not finite"),
    ("g,eps,sigma\n1,0.5,0\n", "sigma must lie in [1e-15, 1]"),
    ("g,eps\n1,0.5,7\n", "line 2: 3 cells for 2 columns"),
    ('[{"g": 1, "eps": 0.5}, {"g": 2}]', "entry 2: column 'eps' is missing"),
    ('[{"g": 1, "eps": 0.5, "sigma": 0.1}, {"g": 2, "eps": 0.4}]', "entry 2: sigma is missing"),
    ('{"g": 1}', "must be a list"),
    ('[{"g": 1, "eps": 0.5}', "not valid JSON"),
]


@pytest.mark.parametrize("text, message", BAD)
def test_bad_tables(text, message):
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(")", r"\)").replace("[", r"\[")):
        parse_data(text, "t")


def test_cli_bad_input_one_line(cli, tmp_path):
    # (eps = 0.01 is reached: the modules cover every u >= 0, so it is not an error)
    cases = {"missing.csv": None, "few.csv": "g,eps\n1,0.9\n", "dup.csv": "g,g,eps\n1,1,0.9\n"}
    for name, text in cases.items():
        path = tmp_path / name
        if text is not None:
            path.write_text(text, encoding="utf-8")
        r = cli("calibrate", "--data", path, "--rho", "1e10")
        assert r.returncode == 2 and r.stdout == "" and len(r.stderr.strip().splitlines()) == 1, (name, r.stderr)
    assert "at least 2" in cli("calibrate", "--data", tmp_path / "few.csv", "--rho", "1e10").stderr
    good = tmp_path / "good.csv"
    good.write_text("g,eps\n1,0.9\n2,0.88\n", encoding="utf-8")
    for extra in (["--eps", "0.9"], ["--plot", tmp_path / "x.txt"], []):
        args = ["calibrate", "--data", good] + extra + (["--rho", "1e10"] if extra else [])
        assert cli(*args).returncode == 2


def test_cli_json_and_plot(cli, tmp_path, truth):
    path = tmp_path / "d.json"
    path.write_text(json.dumps([{"g": float(g), "eps": float(e)} for g, e in zip(G, truth, strict=True)]),
                    encoding="utf-8")
    r = cli("calibrate", "--data", path, "--rho", RHO, "--format", "json")
    doc = json.loads(r.stdout)
    assert set(doc) >= {"model", "criterion", "parameter", "value", "std", "chi2_reduced", "n", "residuals"}
    assert doc["n"] == 20 and abs(float(doc["value"]) / A_TRUE - 1) < 1e-9
    png = tmp_path / "fit.png"
    r = cli("calibrate", "--data", path, "--rho", RHO, "--model", "all", "--format", "json", "--plot", png)
    doc = json.loads(r.stdout)
    assert doc["fits"][0]["model"]["name"] == "viscoelastic" and png.read_bytes()[:4] == b"\x89PNG"
    assert math.isfinite(float(doc["fits"][0]["std"]))


def test_shipped_example_table_is_its_generators_output(tmp_path, monkeypatch):
    # the committed generator writes the shipped table byte for byte; the fit recovers A = 3e-6 within 2 std
    import importlib.util
    import pathlib

    from derivation.applications.fitting import EXAMPLE_DATA, read_data

    script = pathlib.Path(__file__).resolve().parents[2] / "examples" / "make_synthetic_data.py"
    if not script.exists():
        pytest.skip("examples/ is not installed with the package")
    before = pathlib.Path(EXAMPLE_DATA).read_bytes()
    spec = importlib.util.spec_from_file_location("gen", script)
    gen = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(gen)
    written = {}
    monkeypatch.setattr(pathlib.Path, "write_text", lambda self, text, encoding=None: written.setdefault("t", text))
    gen.main()
    assert written["t"].encode() == before
    r = fit(read_data(EXAMPLE_DATA), 1e10)
    assert abs(r.value - 3e-6) < 2 * r.std


@pytest.mark.parametrize("last", ["1.5,0.8", "1.5,abc", "1.5,", "1.5,1.2", "-1,0.5", "1.5,0.8,9", "inf,0.5",
                                  " 1.5 , 0.8 ", "1_5,0.8", "nan,0.5"])
def test_whole_text_reading_agrees_with_line_by_line(last):
    # the plain table read at once, by columns, against the same table with a comment, which is read line by
    # line: the same points, or the same refusal naming the same line
    rows = "".join(f"{0.1 + 0.01 * i:.3f},{0.9 - 0.001 * i:.4f}\n" for i in range(300))
    plain, commented = "g,eps\n" + rows + last + "\n", "g,eps\n" + rows + last + "\n# the end\n"

    def outcome(text):
        try:
            d = parse_data(text)
        except ValueError as exc:
            return str(exc)
        return d.g.tolist(), d.eps.tolist(), d.lines

    assert outcome(plain) == outcome(commented)


def test_a_json_table_by_columns_keeps_the_checks_of_each_entry():
    # a number as a string is read as a number, true is not one; the first failing entry (in table order) is named
    assert parse_data('[{"g": "0.5", "eps": 0.9}, {"g": 1, "eps": 0.8}]').g.tolist() == [0.5, 1.0]
    with pytest.raises(ValueError, match="entry 2: column 'g' is not a number: true"):
        parse_data('[{"g": 0.5, "eps": 0.9}, {"g": true, "eps": 0.8}, {"g": 1, "eps": 2}]')
    with pytest.raises(ValueError, match="entry 2: eps must be in"):
        parse_data('[{"g": 0.5, "eps": 0.9}, {"g": 1, "eps": 2}, {"g": true, "eps": 0.8}]')


JSON_TABLES = ['[{"g": 1.0, "eps": 0.5}, {"g": 2, "eps": 0.25}]', '[{"eps": 0.5, "g": 1.0}]',
               '[{"g": 1.0, "eps": 0.5, "sigma": 0.01}, {"g": 3e-1, "eps": 5E-1, "sigma": 1e-3}]',
               '[{"g": 01, "eps": 0.5}]', '[{"g": +1, "eps": 0.5}]', '[{"g": .5, "eps": 0.5}]', '[{"g": 5., "eps": 0.5}]',
               '[{"g": 1.e5, "eps": 0.5}]', '[{"g": 1_0, "eps": 0.5}]', '[{"g": 1 2, "eps": 0.5}]',
               '[{"g": 1e400, "eps": 0.5}]', '[{"g": NaN, "eps": 0.5}]', '[{"g": 1, "eps": 0.5}, {"eps": 0.5, "g": 2}]',
               '[{"g": 1, "eps": 0.5, "g": 3}]', '[{"g": 1, "eps": 0.5}, {"g": 2, "eps": 0.5, "sigma": 1}]',
               '[{"g":1,"eps":0.5},{"g":,"eps":0.5}]', '[{"g": -0, "eps": 0.5}]', '[{"g": 1, "eps": 1.5}]',
               '[{"g": 1, "eps": 0.5, "note": 2}]', '[{"g": true, "eps": 0.5}]', '[{"g": 2, "eps": 0.5}, 3]',
               '[{"g": "2", "eps": 0.5}]', '[{"g": 1, "eps": 0.5}]\n', '[{"g": 1e5, "eps": 0.9},{"g": 2, "eps": 0.8}]',
               '[{"g":1,"eps":0.5},{"g":2,"eps":0.25}]',
               '[{"g": -1, "eps": 0.5}]', '[{"g": 2, "eps": -0.5}]', '[{"g": -01, "eps": 0.5}]', '[{"g": -.5, "eps": 0.5}]',
               '[ {"g": 1, "eps": 0.5} ]', '[{"g": 1, "eps": 0.5},\n {"g": 2, "eps": 0.5}]', '[{"g": 0, "eps": 0.5}]',
               '[{"g": 0e1, "eps": 0.5}]', '[{"g": 10, "eps": 0.05}]', '[{"g": 1, "eps": 0.5}, {"g": 2, "eps": 0.5 }]',
               json.dumps([{"g": 0.1 * i + 0.05, "eps": 1 / (i + 2), "sigma": 0.01} for i in range(50)], indent=1),
               json.dumps([{"g": 0.1 * i + 0.05, "eps": 1 / (i + 2)} for i in range(50)])]


def _outcome(text):
    try:
        d = parse_data(text, "t.json", "json")
    except ValueError as exc:
        return str(exc)
    return d.g.tolist(), d.eps.tolist(), None if d.sigma is None else d.sigma.tolist(), d.lines


@pytest.mark.parametrize("text", JSON_TABLES)
def test_the_fast_json_reading_gives_what_json_loads_gives(text, monkeypatch):
    # the whole-text route for the common table against json.loads, the route it bypasses: one answer
    from derivation.applications import fitting

    fast = _outcome(text)
    monkeypatch.setattr(fitting, "_plain_json", lambda text: None)
    assert fast == _outcome(text)
