"""Gain tuning from Python: Tune with a Python objective against known optima, and the tuning-file
front end (its errors, its runs in C++, the search replayed from its database)."""
import math
import pathlib
import threading

import numpy as np
import pytest

import blocksim as b

TUNING = """\
variants: [AF_DSC]
scenarios: [sine]
samples_per_cell: 1
seed: 3
plant: analytic
sensors: realistic
database: unused.sqlite
controller: {tau3: [0.0011, 0.0011], eta_w2: [50, 50], laws: {rho3: {gain: [2841, 2841]}}}
parameters:
  - {name: controller.tau2, lower: 0.001, upper: 0.01, log: true}
  - {name: controller.k1, lower: 100, upper: 1000, log: true}
global: {algorithm: direct_l, evaluations: 3}
local: {algorithm: cobyla, evaluations: 2}
"""


def _options(global_evaluations, local, local_evaluations):
    options = b.TuneOptions()
    options.global_stage = b.TuneStage(b.TuneAlgorithm.kDirectL, global_evaluations)
    options.local_stage = b.TuneStage(local, local_evaluations)
    options.local_tolerance = 1e-7
    options.local_step = 0.1
    options.constrained = local != b.TuneAlgorithm.kBobyqa  # BOBYQA alone on a smooth problem
    options.Validate()
    return options


def test_tune_finds_a_shifted_quadratics_minimum_from_a_python_objective():
    centre = np.array([0.4, -1.1])
    calls = []

    def objective(index, values):
        calls.append(index)
        return float(np.sum((np.asarray(values) - centre) ** 2))  # a number: feasible

    parameters = [b.TuneParameter("x", -2, 2), b.TuneParameter("y", -2, 2)]
    for p in parameters:
        p.Validate()
    seen = []
    result = b.Tune(parameters, objective, _options(60, b.TuneAlgorithm.kBobyqa, 200),
                    on_record=lambda r: seen.append(len(r.records)))
    assert result.Found()
    np.testing.assert_allclose(result.Best().values, centre, atol=1e-5)
    assert calls == list(range(len(result.records)))  # each candidate once, in order
    assert seen[-1] == len(result.records)
    values = result.values()
    assert values.shape == (len(result.records), 2)
    assert result.objectives()[result.best] == pytest.approx(result.Best().evaluation.objective)
    assert result.feasible().all() and (result.constraints() == 0).all()
    assert result.records[result.best].stage in (0, 1) and result.records[0].index == 0


def test_an_infeasible_candidate_never_becomes_the_best():
    # f = x, feasible for x >= 0.25 (a tuple: objective, constraint).
    result = b.Tune([b.TuneParameter("x", -1, 1)], lambda i, v: (v[0], 0.25 - v[0]),
                    _options(30, b.TuneAlgorithm.kCobyla, 100))
    assert result.Best().values[0] == pytest.approx(0.25, abs=1e-4)
    best = result.Best().values[0]
    for record in result.records:
        if record.values[0] < best:
            assert not record.evaluation.Feasible()
    evaluation = b.TuneEvaluation(1.0, 0.5, "diverged")
    assert not evaluation.Feasible() and evaluation.note == "diverged"
    assert evaluation.objective == 1.0 and evaluation.constraint == 0.5
    assert "cobyla" in b.TuneAlgorithmNames()


def test_tune_searches_a_log_scale_and_passes_errors_through():
    p = b.TuneParameter("gain", 1e-6, 1, log_scale=True)
    assert p.log_scale and p.name == "gain" and p.lower == 1e-6 and p.upper == 1
    result = b.Tune([p], lambda i, v: (math.log10(v[0]) + 3) ** 2, _options(20, b.TuneAlgorithm.kCobyla, 60))
    assert result.Best().values[0] == pytest.approx(1e-3, rel=1e-3)
    with pytest.raises(ValueError, match="lower 2 must be below upper 1"):
        b.Tune([b.TuneParameter("k", 2, 1)], lambda i, v: 0.0)

    def broken(index, values):
        raise RuntimeError("objective failed")

    with pytest.raises(RuntimeError, match="objective failed"):
        b.Tune([b.TuneParameter("k", 0, 1)], broken)


def test_a_tuning_file_states_what_is_wrong_with_its_line():
    with pytest.raises(ValueError, match="t.yaml:10: key 'parameters\\[0\\].name': no number field 'controller.tua2'"):
        b.ParseTuningFile(TUNING.replace("controller.tau2", "controller.tua2"), "t.yaml")
    with pytest.raises(ValueError, match="cannot open tuning file"):
        b.LoadTuningFile("/nonexistent/tuning.yaml")


def test_the_tuning_file_front_end_runs_in_cpp_and_replays_its_database(tmp_path):
    t = b.ParseTuningFile(TUNING, "t.yaml")
    assert t.variants == [b.Variant.kAfDsc] and t.scenarios == ["sine"] and t.samples_per_cell == 1
    assert t.sensors == "realistic" and t.database == "unused.sqlite" and t.statistic == "mean"
    assert t.metric == b.TuneMetric.kRms and t.validate_scenarios[0] == "sine"
    assert [p.name for p in t.parameters] == ["controller.tau2", "controller.k1"]
    assert not t.parameters[0].relative
    assert t.options.global_stage.evaluations == 3
    assert t.GainsFileName(b.Variant.kAfDsc) == b.TunedGainsFileName("realistic", b.Variant.kAfDsc)
    assert dict(t.Identity())["objective"] == "rms mean"
    options = b.CandidateOptions(t, [0.002, 400], 7)
    assert list(options.controller.k1) == [400, 400]

    # The GIL is released while the runs go on: a Python thread keeps counting meanwhile.
    ticks, done = [], threading.Event()

    def tick():
        while not done.is_set():
            ticks.append(1)
            done.wait(0.01)

    ticker = threading.Thread(target=tick)
    ticker.start()
    runs = b.RunEvaluationSet(t, b.Variant.kAfDsc, [0.002, 400], threads=1)
    done.set()
    ticker.join()
    assert len(ticks) > 3
    assert len(runs) == 1 and runs[0].scenario == "sine" and runs[0].sample_index == 0
    run = runs[0]
    assert not run.diverged and run.reason == "" and run.wall_s > 0 and run.seed != 0
    assert run.stop_time_s == pytest.approx(20, abs=1e-3) and 0 < run.max_abs_error_rad < 0.5
    score = b.Score(t, runs)
    assert score.objective == pytest.approx(np.mean(run.rms_rad)) and score.Feasible()

    db = str(tmp_path / "t.sqlite")
    first = b.TuneVariant(t, b.Variant.kAfDsc, threads=2, database=db)
    again = b.TuneVariant(t, b.Variant.kAfDsc, threads=2, database=db)  # read back, not run
    np.testing.assert_array_equal(first.values(), again.values())
    assert first.best == again.best and first.Found()
    yaml = b.GainsYaml(t, first.Best().values, "a header")
    assert yaml.startswith("# a header\ncontroller:")
    validation = b.ValidateCandidate(t, b.Variant.kAfDsc, first.Best().values, 1, threads=1)
    assert len(validation) == len(t.validate_scenarios)
    assert b.FailureBound(459) <= 0.01 < b.FailureBound(458)


def test_the_failure_bound_is_scipys_clopper_pearson_bound():
    from scipy import stats  # installed by scripts/setup.sh: the independent computation
    for runs, failures, confidence in [(459, 0, 0.99), (459, 89, 0.99), (30, 3, 0.99), (24, 1, 0.95),
                                       (1000, 999, 0.9), (5, 5, 0.99), (100000, 17, 0.999)]:
        want = 1.0 if failures == runs else stats.beta.ppf(confidence, failures + 1, runs - failures)
        assert b.FailureBound(runs, failures, confidence) == pytest.approx(want, rel=1e-9, abs=1e-14)
    for bad in [(0, 0, 0.99), (10, 11, 0.99), (10, -1, 0.99), (10, 1, 1.0), (10, 1, 0.0)]:
        with pytest.raises(ValueError, match="FailureBound"):
            b.FailureBound(*bad)


def test_loop_bounds_make_a_candidate_infeasible_by_its_margins():
    t = b.ParseTuningFile(TUNING + "loop: {min_disk_margin: 0.05, scenarios: [sine]}\n", "t.yaml")
    assert t.loop.Any() and t.loop.min_disk_margin == 0.05 and t.loop.scenarios == ["sine"]
    assert math.isnan(t.loop.max_spectral_radius) and math.isnan(t.loop.min_delay_margin_s)
    assert t.loop.at_s == 0
    assert "loop" in dict(t.Identity())
    loops = b.AnalyzeCandidateLoops(t, b.Variant.kAfDsc, [0.002, 400])
    assert len(loops) == 1 and loops[0].scenario == "sine" and loops[0].error == ""
    loop = loops[0]
    assert 0 < loop.loop_radius < 1 and loop.disk_margin > 0 and loop.delay_margin_s > 0
    assert loop.wall_s > 0
    runs = b.RunEvaluationSet(t, b.Variant.kAfDsc, [0.002, 400], threads=1)
    # A bound twice the margin found: short by half of it.
    t.loop.min_disk_margin = 2 * loop.disk_margin
    score = b.Score(t, runs, loops)
    assert score.constraint == pytest.approx(0.5) and not score.Feasible()
    assert "sine loop: disk margin" in score.note
    t.loop = b.LoopBounds()  # no bounds: the loops are not asked for
    assert not t.loop.Any() and b.AnalyzeCandidateLoops(t, b.Variant.kAfDsc, [0.002, 400]) == []
