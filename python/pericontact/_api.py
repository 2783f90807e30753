"""The classes and studies of the package (imported into ``pericontact``)."""

import copy
import errno
import io
import os
import re
import sys
import time

import numpy as np

from . import _core

InputError = _core.InputError
ModelLimitError = _core.ModelLimitError

InputError.__doc__ = """Bad input: a key of the case, its value or a study's argument.

A ``ValueError``. ``str(error)`` reads "lattice.pitch = -1: must be > 0"; the parts are
``error.key`` (the dotted key, as in the case file: "lattice.pitch", "level[2].height",
"solver.grid"), ``error.value`` (the value given, printed) and ``error.allowed`` (what would
have been accepted). Nothing has been solved when it is raised."""

ModelLimitError.__doc__ = """The load is beyond the localization model's range.

A ``RuntimeError``: the contact spots would touch (a reaching half the nearest-neighbour
distance), where the localization method's circular spots no longer hold. ``error.largest``
maps each load quantity ("load_per_indenter", "nominal_pressure", "P_prime", "pbar_prime",
...) to the largest value the model carries. The FFT method (``method="fft"``) solves such
loads."""


def _input_error(key, value, allowed):
    """An InputError raised by the package itself, with the same parts as the core's."""
    error = InputError("%s = %s: %s" % (key, value, allowed))
    error.key, error.value, error.allowed = key, value, allowed
    return error


# ---------------------------------------------------------------------------------------------
# Cases

_STEP = re.compile(r"^([^\[\]]+)(?:\[(\d+)\])?$")


class Case:
    """A case: the tables of a case file (material, lattice, indenter, levels, load, solver,
    sweep, stress), validated.

    Build it from a file, from TOML text or from the tables as dicts::

        case = pc.Case.from_file("examples/seed_fig4.toml")
        case = pc.Case.from_toml(text)
        case = pc.Case({"material": {"contact_modulus": 1.0},
                        "lattice": {"kind": "hexagonal", "pitch": 0.25},
                        "indenter": {"shape": "sphere", "radius": 1.0},
                        "load": {"P_prime": 0.0044}})

    The keys and their meaning are those of the case file (docs/input.md). Several levels are a
    list of tables under "level" (the file's ``[[level]]``). Every change is validated at once:
    a bad key or value raises :class:`InputError` naming it, and the case is left as it was.

    ``base_dir`` is where relative paths inside the case (a profile table, a height map) are
    found; ``from_file`` uses the file's folder.
    """

    def __init__(self, tables, base_dir=".", source="<dict>"):
        if isinstance(tables, Case):
            tables, base_dir, source = tables.tables, tables.base_dir, tables.source
        if not isinstance(tables, dict):
            raise _input_error("case", type(tables).__name__,
                               "a case is a dict of its tables ({'material': {...}, ...})")
        self._tables = copy.deepcopy(tables)
        self._base_dir = os.fspath(base_dir)
        self._source = source
        self._handle = _core.CaseHandle(self._tables, self._base_dir, source)

    @classmethod
    def from_file(cls, path):
        """The case of a TOML case file; relative paths inside are taken from its folder."""
        path = os.fspath(path)
        if not os.path.exists(path):
            raise FileNotFoundError(errno.ENOENT, "no case file here", path)
        if os.path.isdir(path):
            raise IsADirectoryError(errno.EISDIR, "a folder, not a case file", path)
        return cls(_core.read_tables(path), _core.case_folder(path), path)

    @classmethod
    def from_toml(cls, text, base_dir="."):
        """The case of TOML text (the content of a case file)."""
        return cls(_core.parse_tables(text), base_dir, "<string>")

    @property
    def tables(self):
        """The case's tables as given (a copy: change the case with :meth:`set`)."""
        return copy.deepcopy(self._tables)

    @property
    def resolved(self):
        """The input with every default filled in (the "input" object of summary.json)."""
        return self._handle.resolved

    @property
    def base_dir(self):
        """The folder relative paths are taken from."""
        return self._base_dir

    @property
    def source(self):
        """Where the case came from: the file name, "<string>" or "<dict>"."""
        return self._source

    @property
    def levels(self):
        """The number of levels (sites of the basis); 0 for a height map."""
        return self._handle.levels

    @property
    def method(self):
        """solver.method: "localization", "fft" or "both"."""
        return self._handle.method

    def get(self, key, default=None):
        """The value of a dotted key as given ("lattice.pitch", "level[2].height"), or
        ``default`` where the case does not give it (see :attr:`resolved` for defaults)."""
        at = self._tables
        for step in key.split("."):
            match = _STEP.match(step)
            if match is None or not isinstance(at, dict) or match.group(1) not in at:
                return default
            at = at[match.group(1)]
            if match.group(2) is not None:
                k = int(match.group(2))
                if not isinstance(at, list) or not 1 <= k <= len(at):
                    return default
                at = at[k - 1]
        return copy.deepcopy(at)

    def set(self, key, value):
        """Sets a dotted key, as ``--set KEY=VALUE`` on the command line, and returns the case.

        ``case.set("lattice.pitch", 0.2)``, ``case.set("level[2].height", -0.01)``,
        ``case.set("solver.grid", (256, 448))``. A quantity of the load replaces the one given
        (``case.set("load.pbar_prime", 0.12)`` drops ``P_prime``); ``level[k+1]`` adds a level;
        ``None`` removes the key (its default applies).
        Raises :class:`InputError` naming the key for a bad key or value, leaving the case
        unchanged.
        """
        tables = _core.set_key(self._tables, key, value)
        handle = _core.CaseHandle(tables, self._base_dir, self._source)
        self._tables, self._handle = tables, handle
        return self

    def with_(self, overrides=None, **more):
        """A copy of the case with dotted keys changed: ``case.with_({"lattice.pitch": 0.2})``
        or ``case.with_(**{"lattice.pitch": 0.2, "load.P_prime": 0.01})``; plain keyword
        names set top-level keys. The case itself is unchanged."""
        out = Case(self._tables, self._base_dir, self._source)
        for key, value in {**(overrides or {}), **more}.items():
            out.set(key, value)
        return out

    def __repr__(self):
        return "Case(%r, %d level%s, method %s)" % (
            self._source, self.levels, "" if self.levels == 1 else "s", self.method)


def _as_case(case):
    if isinstance(case, Case):
        return case
    if isinstance(case, (str, os.PathLike)):
        return Case.from_file(case)
    if isinstance(case, dict):
        return Case(case)
    raise TypeError("case must be a pericontact.Case, a dict of tables or a case file's path, "
                    "not " + type(case).__name__)


def _with_table(case, table, keys, drop_none=True):
    if drop_none:
        keys = {k: v for k, v in keys.items() if v is not None}
    if not keys:
        return case
    return case.with_({table + "." + k: v for k, v in keys.items()})


# ---------------------------------------------------------------------------------------------
# Progress

def _progress(progress):
    """The core's callback for ``progress``: None (silent), True (a line on stderr with the
    elapsed time) or a callable taking the message."""
    if progress is None or progress is False:
        return None
    if progress is True:
        start = time.monotonic()

        def printer(message):
            sys.stderr.write("\r[%6.1f s] %-66.66s" % (time.monotonic() - start, message))
            sys.stderr.flush()
        return printer
    if not callable(progress):
        raise TypeError("progress must be None, True or a callable taking a message")
    return progress


def _end_progress(progress):
    if progress is True:
        sys.stderr.write("\r%78s\r" % "")
        sys.stderr.flush()


def _run(study, progress, *args):
    try:
        return study(*args, _progress(progress))
    finally:
        _end_progress(progress)


# ---------------------------------------------------------------------------------------------
# Files as data

def _csv(content):
    """A CSV file's columns: numbers as float arrays, others (status) as lists of str."""
    lines = content.decode().splitlines()
    header = lines[0].split(",")
    rows = [line.split(",") for line in lines[1:] if line]
    out = {}
    for k, name in enumerate(header):
        column = [row[k] for row in rows]
        try:
            out[name] = np.array([float(v) for v in column])
        except ValueError:
            out[name] = column
    return out


def _npy(content):
    return np.load(io.BytesIO(content), allow_pickle=False)


class _Files:
    """Results that are also the files the command line writes."""

    def files(self):
        """The files the command line writes for this result: {name: bytes}."""
        if self._files is None:
            self._files = dict(self._handle.files())
        return self._files

    def write(self, folder, force=False):
        """Writes the command line's files into ``folder`` as one unit: the folder is replaced
        whole (the previous run's files go). A folder holding files pericontact did not write
        is refused (:class:`InputError`, key "output") unless ``force``."""
        _core.write_files(os.fspath(folder), list(self.files().items()), force)
        return folder


# ---------------------------------------------------------------------------------------------
# Results

class Result(_Files):
    """The solution at one load, by either method: what ``pericontact solve`` reports.

    Every key of summary.json is an attribute: ``r.contact_radius``, ``r.max_pressure``,
    ``r.contact_area_fraction``, ``r.load_per_indenter``, ``r.nominal_pressure``,
    ``r.isolated`` (the isolated indenter, Hertz for spheres), ``r.dimensionless``,
    ``r.relative_difference``, ``r.levels`` (several levels: one dict per level), ... and
    ``r.summary()`` is summary.json as a dict (None where the file has null).

    Arrays: ``r.pressure`` is the FFT method's pressure field, shape (nx, ny) at the pixel
    centres ``r.x``, ``r.y`` (``r.fields`` has the gap, displacement and height too), or the
    localization method's pressure on the spot on a polar grid, shape (len(r.r), len(r.theta));
    ``r.polar(level, radii, angles)`` gives any level's, ``r.profile(level)`` the radial
    profiles of pressure_profile.csv beside the isolated indenter's.
    """

    def __init__(self, case, handle):
        self.case = case
        self._handle = handle
        self._summary = None
        self._files = None
        self._fields = None

    @property
    def method(self):
        """The method that solved: "localization" or "fft"."""
        return self._handle.method

    @property
    def converged(self):
        """Whether the solve met its tolerance (else the last iterate is reported)."""
        return self._handle.converged

    @property
    def message(self):
        """Why the solve did not converge ("" where it did)."""
        return self._handle.message

    def summary(self):
        """summary.json of this solution, as a dict (a copy)."""
        if self._summary is None:
            self._summary = self._handle.summary()
        return copy.deepcopy(self._summary)

    def __getattr__(self, name):
        if name.startswith("_"):
            raise AttributeError(name)
        if self._summary is None:
            self._summary = self._handle.summary()
        if name in self._summary:
            return copy.deepcopy(self._summary[name])
        raise AttributeError("%r: not a key of this solution's summary (keys: %s)"
                             % (name, ", ".join(sorted(self._summary))))

    def __dir__(self):
        return sorted(set(super().__dir__()) | set(self.summary()))

    @property
    def fields(self):
        """The FFT method's fields, (nx, ny) arrays: pressure, gap, displacement, height; and the
        pixel centres x (nx), y (ny). Empty for the localization method."""
        if self._fields is None:
            self._fields = self._handle.fields()
        return self._fields

    def polar(self, level=1, radii=41, angles=72):
        """The localization method's pressure on the spot of ``level`` (1-based) on a polar grid
        about its centre: {"r": radii, "theta": angles, "pressure": (radii, angles)}. Zero out
        of contact; empty for the FFT method."""
        if not isinstance(level, int) or level < 1:
            raise _input_error("level", repr(level), "levels count from 1")
        if radii < 2 or angles < 1:
            raise _input_error("radii" if radii < 2 else "angles", repr(min(radii, angles)),
                               "radii >= 2 and angles >= 1")
        return self._handle.polar(level - 1, radii, angles)

    @property
    def pressure(self):
        """The pressure: the FFT field (nx, ny), or the localization spot's polar grid
        (len(r), len(theta))."""
        if self.method == "fft":
            return self.fields["pressure"]
        return self.polar()["pressure"]

    @property
    def r(self):
        """Radii of :attr:`pressure`'s polar grid (localization)."""
        return self.polar()["r"]

    @property
    def theta(self):
        """Angles of :attr:`pressure`'s polar grid (localization), from the x axis."""
        return self.polar()["theta"]

    @property
    def x(self):
        """Pixel centres along x of the FFT fields."""
        return self.fields.get("x")

    @property
    def y(self):
        """Pixel centres along y of the FFT fields."""
        return self.fields.get("y")

    def profile(self, level=None):
        """The radial pressure profiles of the localization method (pressure_profile.csv, or
        pressure_profile_<level>.csv for several levels): r, r_over_a, pressure_neighbour,
        pressure_gap, pressure_isolated as arrays. None where the solution has none."""
        name = "pressure_profile.csv" if level is None else "pressure_profile_%d.csv" % level
        content = self.files().get(name)
        if content is None and level is None and self.case.levels > 1:
            content = self.files().get("pressure_profile_1.csv")
        return None if content is None else _csv(content)

    def __repr__(self):
        s = self.summary()
        number = lambda key: _short(s.get(key))
        levels = self.case.levels
        radius = "a" if levels <= 1 else "mean a"
        if self.case.get("surface") is not None:
            radius = "mean spot radius"
        text = "%s = %s, area fraction %s, p_max = %s, P = %s, pbar = %s" % (
            radius, number("contact_radius"), number("contact_area_fraction"),
            number("max_pressure"), number("load_per_indenter"), number("nominal_pressure"))
        if levels > 1:
            touching = sum(1 for level in s.get("levels", []) if level.get("in_contact"))
            text += ", %d of %d levels in contact" % (touching, levels)
        return "Result(%s: %s; %s)" % (self.method, text,
                                       "converged" if self.converged else "NOT converged")


def _short(value):
    """A number for a one-line summary (4 significant digits), "n/a" for None or NaN."""
    if value is None or (isinstance(value, float) and value != value):
        return "n/a"
    return "%.4g" % value


class Sweep(_Files):
    """A series of loads: what ``pericontact sweep`` writes.

    ``s.columns`` maps curve.csv's column names (contact_radius, load_per_indenter,
    nominal_pressure, max_pressure, ..., isolated_contact_radius, ..., per level
    ``contact_radius_<m>``, ...) to arrays, one value per point, and "status" to a list of
    "ok", "beyond_model" or "not_converged"; ``s["contact_radius"]`` is a column.
    ``s.summary()`` is sweep.json.
    """

    def __init__(self, case, handle, quantity, values):
        self.case = case
        self._handle = handle
        self._files = None
        self.quantity = quantity
        self.values = np.asarray(values, dtype=float)
        self.columns = handle.columns()

    def __getitem__(self, name):
        return self.columns[name]

    @property
    def status(self):
        """Each point's status: "ok", "beyond_model" (NaN values) or "not_converged"."""
        return self.columns["status"]

    @property
    def beyond_model(self):
        """How many points are beyond the localization model's limit."""
        return self._handle.beyond_model

    @property
    def not_converged(self):
        """How many solves did not converge."""
        return self._handle.not_converged

    def summary(self):
        """sweep.json, as a dict."""
        import json
        return json.loads(self.files()["sweep.json"])

    def __repr__(self):
        counts = {}
        for status in self.status:
            counts[status] = counts.get(status, 0) + 1
        spread = ("%s ... %s" % (_short(self.values[0]), _short(self.values[-1]))
                  if len(self.values) else "no values")
        return "Sweep(%s = %s, %d points: %s; %d columns in .columns)" % (
            self.quantity, spread, len(self.values),
            ", ".join("%d %s" % (n, k) for k, n in counts.items()), len(self.columns))


class Comparison(dict, _Files):
    """Both methods on one case: a dict equal to comparison.json, with the two solutions as
    ``c.fft`` and ``c.localization`` (a :class:`Result`, None beyond the model's limit)."""

    def __init__(self, case, handle):
        dict.__init__(self, handle.json())
        self.case = case
        self._handle = handle
        self._files = None
        self.fft = Result(case, handle.fft())
        local = handle.localization()
        self.localization = None if local is None else Result(case, local)

    def __repr__(self):
        parts = []
        for key, name in (("contact_radius", "a"), ("max_pressure", "p_max")):
            q = self.get(key) or {}
            difference = q.get("relative_difference")
            parts.append("%s: localization %s, fft %s (%s)" % (
                name, _short(q.get("localization")), _short(q.get("fft")),
                "n/a" if difference is None else "%+.2f %%" % (100 * difference)))
        trust = (self.get("recommendation") or {}).get("method")
        return "Comparison(%s; trust %s)" % ("; ".join(parts), trust or "neither")


class Stress(_Files):
    """The stresses under the surface: what ``pericontact stress`` writes.

    ``st.profiles`` maps each depth profile's name ("spot_centre", "gap_centre", "point_1",
    per level "spot_centre_<m>", ...) to its columns (z, sxx, syy, szz, sxy, sxz, syz, s1, s2,
    s3, tau_max, von_mises) as arrays; ``st.maxima`` has the largest tau_max and von Mises
    stress and where they are; ``st.yield_onset`` the nominal pressure at first yield (with
    stress.yield_stress); ``st.planes`` the maps (12, nx, ny) and ``st.volume`` the volume
    (12, nx, ny, nz) where asked for; ``st.summary()`` is summary.json, ``st.solution`` the
    :class:`Result` the stresses come from.
    """

    def __init__(self, case, handle):
        import json
        self.case = case
        self._handle = handle
        self._files = None
        self.solution = Result(case, handle.solution())
        self._summary = json.loads(self.files()["summary.json"])
        self.stress = self._summary["stress"]
        self.profiles = {name[len("profile_"):-len(".csv")]: _csv(content)
                         for name, content in self.files().items()
                         if name.startswith("profile_") and name.endswith(".csv")}
        self.maxima = {k: self.stress[k] for k in ("tau_max", "von_mises", "tensile")
                       if k in self.stress}
        self.yield_onset = self.stress.get("yield_onset")

    def __repr__(self):
        parts = []
        for key, name in (("tau_max", "tau_max"), ("von_mises", "von Mises")):
            m = self.maxima.get(key) or {}
            parts.append("%s %s at z = %s" % (name, _short(m.get("max")), _short(m.get("z"))))
        onset = self.yield_onset
        if onset is not None:
            parts.append("first yield at pbar = %s" % _short(onset.get("nominal_pressure")))
        return "Stress(%s, pbar = %s: %s)" % (self.solution.method,
                                              _short(self.stress.get("nominal_pressure")),
                                              ", ".join(parts))

    def summary(self):
        """summary.json of the stress run (the solution's keys and "stress"), as a dict."""
        return copy.deepcopy(self._summary)

    @property
    def planes(self):
        """The maps of stress.planes: one (12, nx, ny) array per depth (fields in
        summary()["stress"]["fields"])."""
        names = sorted((n for n in self.files() if re.match(r"plane_\d+\.npy$", n)),
                       key=lambda n: int(n[6:-4]))
        return [_npy(self.files()[n]) for n in names]

    @property
    def volume(self):
        """The volume (12, nx, ny, nz) with stress.volume = true, else None."""
        content = self.files().get("volume.npy")
        return None if content is None else _npy(content)


# ---------------------------------------------------------------------------------------------
# Resources

def set_memory_limit(bytes_):
    """Sets the memory a request may take, in bytes (the command line's ``--max-memory``); 0
    restores the default, half the machine's memory. Requests estimated above it (a localization
    system, an FFT grid, stress maps) raise :class:`InputError` naming the key before they
    start."""
    _core.set_memory_limit(float(bytes_))


def memory_limit():
    """The memory a request may take, in bytes (see :func:`set_memory_limit`)."""
    return _core.memory_limit()


# ---------------------------------------------------------------------------------------------
# Studies

def solve(case, method=None, progress=None, **solver):
    """Solves the case at its [load]: the contact radius, loads, pressures, contact area.

    ``case`` is a :class:`Case` (or a dict of tables, or a case file's path). ``method``
    ("localization" or "fft") and any other keyword, a key of the [solver] table, override the
    case's for this solve: ``pc.solve(case, method="fft", grid=(256, 448))``,
    ``pc.solve(case, rings=2)``.

    ``progress``: None (silent), True (a line on stderr with the elapsed time, the grid, the
    iteration and the residual of long FFT solves) or a callable given each message. Ctrl-C
    stops a solve. The solve releases the GIL: threads may solve side by side.

    Returns a :class:`Result`. Raises :class:`InputError` (naming the key) for a bad case or
    override, :class:`ModelLimitError` where the localization model's spots would touch. A solve
    that does not converge is returned with ``converged`` False.
    """
    case = _with_table(_as_case(case), "solver", {"method": method, **solver})
    return Result(case, _run(_core.solve, progress, case._handle))


def sweep(case, quantity=None, values=None, progress=None, **solver):
    """Solves the case at a series of loads: the curve of ``pericontact sweep``.

    ``quantity`` is a load key ("load_per_indenter", "nominal_pressure", "contact_radius",
    "P_prime", "pbar_prime", "load_per_cell", "approach") and ``values`` its values in order:
    ``pc.sweep(case, "pbar_prime", np.linspace(0.005, 0.15, 50))``. Without them the case's
    [sweep] table is used. Each point starts from the previous one. Points beyond the
    localization model keep their row (status "beyond_model", NaN values). Keywords override
    [solver] keys (``method="both"`` solves every point by both methods).

    Returns a :class:`Sweep` (``s.columns``: curve.csv's columns as arrays).
    """
    case = _with_table(_as_case(case), "solver", solver)
    if quantity is None:
        if values is not None:
            raise _input_error("quantity", "(missing)", "the load quantity the values are of")
        if not case._handle.has_sweep:
            raise _input_error("sweep", "(missing)", "give quantity and values, or a [sweep] table")
        quantity, values = case._handle.sweep_quantity, case._handle.sweep_values
    elif values is None:
        raise _input_error("values", "(missing)", "the values of %s to solve at" % quantity)
    if isinstance(values, (str, bytes)):
        raise _input_error("values", repr(values)[:60],
                           "a sequence of numbers (a list, a tuple, a NumPy array), not text")
    try:
        values = [float(v) for v in np.ravel(np.asarray(values, dtype=float))]
    except (TypeError, ValueError):
        raise _input_error("values", repr(values)[:60], "a sequence of numbers") from None
    if not values:
        raise _input_error("values", "[]", "at least one value of %s" % quantity)
    return Sweep(case, _run(_core.sweep, progress, case._handle, quantity, values), quantity,
                 values)


def compare(case, progress=None, **solver):
    """Solves the case's [load] by both methods and compares them (``pericontact compare``).

    Returns a :class:`Comparison`: a dict equal to comparison.json (for contact_radius,
    contact_area_fraction, max_pressure, load_per_indenter and per level: "localization",
    "fft", "relative_difference"; the pressure profiles' difference; the recommendation), with
    ``.fft`` and ``.localization`` the two :class:`Result` objects. Keywords override [solver]
    keys (``grid=(256, 448)``, ``rings=2``).
    """
    case = _with_table(_as_case(case), "solver", solver)
    return Comparison(case, _run(_core.compare, progress, case._handle))


def stress(case, method=None, progress=None, **stress_keys):
    """The stress field under the surface at the case's [load] (``pericontact stress``).

    ``method`` overrides solver.method; other keywords are keys of the [stress] table:
    ``pc.stress(case, planes=[0.08], yield_stress=0.5)``, ``max_depth=1.0``, ``points=101``;
    ``None`` removes a key of the case (``yield_stress=None``: no yield search).
    Returns a :class:`Stress`: depth profiles through a spot's centre and the centre of the
    unloaded zone, maps, the largest tau_max and von Mises stress, and the yield onset.
    """
    case = _with_table(_as_case(case), "solver", {"method": method})
    case = _with_table(case, "stress", stress_keys, drop_none=False)
    return Stress(case, _run(_core.stress, progress, case._handle))
