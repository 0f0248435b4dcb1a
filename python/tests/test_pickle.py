"""Models pickle by their source text and loader options, rebuild to the same bits, and are
rebuilt once per process (cached)."""
import pickle

import numpy as np
import pytest

import eldyn
from conftest import CASES, path, states


@pytest.mark.parametrize("case", sorted(CASES))
def test_pickle_round_trip_gives_the_same_model(case):
    file, options = CASES[case]
    model = eldyn.load(path(file), **options)
    eldyn._CACHE.clear()
    copy = pickle.loads(pickle.dumps(model))
    assert copy is not model
    assert (copy.n, copy.joint_names, copy.frame_names, copy.source, copy.options) == \
        (model.n, model.joint_names, model.frame_names, model.source, model.options)
    assert np.array_equal(copy.gravity, model.gravity)
    for q, qd, qdd, tau in states(model.n, count=2):
        assert np.array_equal(eldyn.rnea(copy, q, qd, qdd), eldyn.rnea(model, q, qd, qdd))
        assert np.array_equal(eldyn.aba(copy, q, qd, tau), eldyn.aba(model, q, qd, tau))
        assert np.array_equal(eldyn.lagrange.mass_matrix(copy, q), eldyn.lagrange.mass_matrix(model, q))
    # rebuilt once: the second unpickling is the cached model
    assert pickle.loads(pickle.dumps(model)) is copy


def test_with_gravity_pickles_with_its_gravity():
    model = eldyn.load(path("models/ur5.urdf")).with_gravity([0, 0, -1.62])
    copy = pickle.loads(pickle.dumps(model))
    assert np.array_equal(copy.gravity, [0, 0, -1.62])
    q = np.full(6, 0.3)
    assert np.array_equal(eldyn.gravity(copy, q), eldyn.gravity(model, q))


def test_models_made_in_code_do_not_pickle():
    model = eldyn.control.with_parameter_error(eldyn.load(path("models/ur5.urdf")), 10, 1)
    with pytest.raises(TypeError, match="cannot be pickled"):
        pickle.dumps(model)


def test_options_are_copies():
    model = eldyn.load(path("models/ur5.urdf"), gravity=[0, 0, -9.0])
    model.options["gravity"] = [1, 2, 3]
    moon = model.with_gravity([0, 0, -1.62])
    assert model.options == {"gravity": [0.0, 0.0, -9.0]}
    assert moon.options == {"gravity": [0.0, 0.0, -1.62]}
