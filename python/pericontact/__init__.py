"""pericontact: periodic contact of a regular array of indenters with an elastic half-space.

A lattice of axisymmetric indenters (spheres, cones, power-law and tabulated profiles, flat
punches), at one or several height levels, or any periodic height map, pressed into an elastic
half-space. Two methods: Goryacheva's localization method (fast; spots apart) and an exact
periodic FFT boundary-element solver. The names are those of the C++ library and of the case
file (docs/input.md)::

    import pericontact as pc
    case = pc.Case.from_file("examples/seed_fig4.toml")
    r = pc.solve(case)                        # pc.solve(case, method="fft")
    r.contact_radius, r.max_pressure, r.contact_area_fraction, r.converged
    s = pc.sweep(case, "pbar_prime", [0.01, 0.05, 0.1])
    c = pc.compare(case)                      # dict equal to comparison.json
    st = pc.stress(case)                      # profiles, maxima, yield onset

Studies: :func:`solve`, :func:`sweep`, :func:`compare`, :func:`stress`; design studies in
:mod:`pericontact.design` (``pc.design.solve_for``, ``pc.design.map``). Cases: :class:`Case`.
Results: :class:`Result`, :class:`Sweep`, :class:`Comparison`, :class:`Stress`. Errors:
:class:`InputError` (a ValueError naming the key), :class:`ModelLimitError`.
Figures of the seed paper: ``python3 -m pericontact.figures``; plots of a command-line run:
``python3 -m pericontact.plot OUTDIR``.
"""

import os as _os

# OpenMP threads that sleep while they wait (the runtime reads this when the core module loads
# it): spinning threads slow everything else on a busy machine, and gain nothing measurable on
# an idle one. A value the user set is kept.
_os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

from ._api import (Case, Comparison, InputError, ModelLimitError, Result, Stress, Sweep,
                   compare, memory_limit, set_memory_limit, solve, stress, sweep)
from ._core import version as __version__
from . import design

__all__ = ["Case", "Comparison", "InputError", "ModelLimitError", "Result", "Stress", "Sweep",
           "compare", "design", "memory_limit", "set_memory_limit", "solve", "stress", "sweep",
           "__version__"]
