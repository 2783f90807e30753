"""Design studies: which value of one key meets targets on the results, and maps of the
results over two keys -- ``pericontact design`` and ``pericontact design map`` from Python.

    import pericontact as pc
    case = pc.Case.from_file("examples/design_steel_texture.toml")
    answer = pc.design.solve_for(case, vary="lattice.pitch", within=(5, 40),
                                 targets={"max_pressure": ("<=", 1.2e3),
                                          "contact_area_fraction": (">=", 0.03)})
    answer["met"], answer["feasible"], answer["checks"]
    m = pc.design.map(case, {"lattice.pitch": np.linspace(5, 40, 60),
                             "load.nominal_pressure": np.linspace(1, 50, 60)})
    m["results"]["max_pressure"]          # a (60, 60) array

Both release the GIL while they compute and take ``progress`` (None, True or a callable) as
the studies do. The results a target may name are those of ``pericontact design --help``.
"""

import numpy as np

from . import _api
from ._api import _as_case, _progress, _end_progress, _core

_RELATIONS = ("=", "<=", ">=")


def _target_texts(targets):
    """Targets as the command line writes them: from {result: (relation, value)}, a list of
    such pairs or of strings "max_pressure<=1.2e3"."""
    if isinstance(targets, dict):
        items = list(targets.items())
    else:
        items = list(targets)
    texts = []
    for item in items:
        if isinstance(item, str):
            texts.append(item)
            continue
        result, condition = item
        if isinstance(condition, (tuple, list)) and len(condition) == 2:
            relation, value = condition
        else:
            relation, value = "=", condition
        if relation not in _RELATIONS:
            raise _api._input_error("targets", repr(relation),
                                    "the relation must be one of " + ", ".join(_RELATIONS))
        texts.append("%s%s%r" % (result, relation, float(value)))
    if not texts:
        raise _api._input_error("targets", "(none)",
                                "at least one, e.g. {\"max_pressure\": (\"<=\", 1.2e3)}")
    return texts


def solve_for(case, vary, within, targets, samples=33, progress=None):
    """Varies the key ``vary`` over ``within = (from, to)`` until every target holds; returns
    the content of design.json as a dict: ``met``, ``roots`` (targets with "="), ``feasible``
    (the intervals where every inequality holds, each with where its ends come from),
    ``beyond_model`` (where the localization model does not hold), ``best`` (the closest point
    where not met), ``checks`` (both methods' values at the answer and their relative
    difference), ``samples`` and ``evaluations``."""
    case = _as_case(case)
    low, high = within
    try:
        return _core.design_solve(case._tables, case.base_dir, case.source, vary, float(low),
                                  float(high), _target_texts(targets), int(samples),
                                  _progress(progress))
    finally:
        _end_progress(progress)


def map(case, axes, targets=None, progress=None):
    """Solves the case at every point of the grid of two keys, ``axes = {key: values, key2:
    values}`` (2 to 1000 values each), by the fast method, in parallel; returns a dict: ``keys``,
    ``values`` (the two axes as arrays), ``results`` ({name: array of shape (n1, n2)}, NaN where
    a point has none), ``status`` (n1 lists of n2 strings: ok, beyond_model, not_converged,
    input_error), ``feasible`` (a boolean array: every target holds), ``method``, ``seconds``."""
    case = _as_case(case)
    if len(axes) != 2:
        raise _api._input_error("axes", "%d keys" % len(axes), "a map has two")
    (key1, values1), (key2, values2) = list(axes.items())
    values1 = np.asarray(values1, dtype=float).ravel()
    values2 = np.asarray(values2, dtype=float).ravel()
    texts = _target_texts(targets) if targets else []
    try:
        out = _core.design_map(case._tables, case.base_dir, case.source, key1, values1.tolist(),
                               key2, values2.tolist(), texts, _progress(progress))
    finally:
        _end_progress(progress)
    out["values"] = (values1, values2)
    return out
