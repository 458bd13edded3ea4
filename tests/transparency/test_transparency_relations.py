import json

import numpy as np

from engine.transparency import relations as rel
from engine.transparency.relations_data import generate


def test_models_from_the_data_file_classify_held_out_examples():
    models = rel.load_models()
    held_out = [e for e in rel.load_examples().examples if e.split == "test"]
    verdicts = [(rel.holds(models, rel.Relation(e.relation, "a", "b"), {"a": e.a, "b": e.b}), e.label) for e in held_out]
    positives = [v for v, label in verdicts if label]
    negatives = [v for v, label in verdicts if not label]
    assert np.mean([v == label for v, label in verdicts]) >= 0.85
    assert np.mean(positives) >= 0.7
    assert 1 - np.mean(negatives) >= 0.9


def test_training_the_example_file_reproduces_the_packaged_models(tmp_path):
    out = tmp_path / "models.json"
    trained = rel.train(rel.EXAMPLES_PATH, out)
    assert trained == rel.load_models()
    assert json.loads(out.read_text()) == json.loads(rel.MODELS_PATH.read_text())


def test_the_example_file_comes_from_the_seeded_generator():
    assert generate.generate() == json.loads(rel.EXAMPLES_PATH.read_text())


def test_a_model_is_the_mean_and_sample_covariance_of_its_examples():
    samples = np.array([[-0.1, 0.0, 0.0], [-0.2, 0.02, 0.01], [-0.15, -0.03, 0.0], [-0.12, 0.01, -0.01]])
    model = rel.fit(rel.LEFT_OF, samples)
    assert np.allclose(model.mean, samples.mean(axis=0))
    assert np.allclose(model.cov, np.cov(samples, rowvar=False, ddof=1))
    assert rel.mahalanobis(model, np.array(model.mean)) == 0.0


def test_a_relation_holds_within_two_deviations_only():
    models = rel.load_models()
    left = models.get(rel.LEFT_OF)
    sd_x = np.sqrt(left.cov[0][0])
    mean = np.array(left.mean)
    near = {"a": tuple(mean + [1.5 * sd_x, 0, 0]), "b": (0.0, 0.0, 0.0)}
    far = {"a": tuple(mean + [2.5 * sd_x, 0, 0]), "b": (0.0, 0.0, 0.0)}
    r = rel.Relation(rel.LEFT_OF, "a", "b")
    assert rel.holds(models, r, near)
    assert not rel.holds(models, r, far)


def test_next_to_is_a_one_dimensional_gaussian_on_distance():
    model = rel.load_models().get(rel.NEXT_TO)
    assert model.feature == rel.DISTANCE and len(model.mean) == 1


def test_true_relations_of_a_clear_arrangement():
    found = rel.true_relations(rel.load_models(), {"a": (-0.15, 0.0, 0.0), "b": (0.0, 0.0, 0.0)})
    names = {str(r) for r in found}
    assert {"Left_Of(a,b)", "Right_Of(b,a)", "Next_To(a,b)", "Next_To(b,a)"} <= names
    assert "Right_Of(a,b)" not in names and "Top_Of(a,b)" not in names


def test_parse_relation_reads_the_task_file_form():
    assert rel.parse_relation("Left_Of(panel, tag_17)") == rel.Relation("Left_Of", "panel", "tag_17")
