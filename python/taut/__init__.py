"""taut: shapes of thick, self-avoiding curves.

Curves are taut.Link objects (one (N, 3) numpy array per component). The calls run the C++
library: measure (thickness, ropelength, struts and kinks), tighten (the default pipeline of
`taut tighten`), identify (knot and link types), make (curves from names and codes), read and
write (curve files). Bad input raises ValueError with the library's "FILE:LINE: ..." message.
See docs/python.md.
"""

from ._core import Link, __version__, adsorb, atlas_rows, identify, inflate, make, mesh, read, relax, shipped_atlas
from ._core import _tighten

__all__ = ["Link", "TightenResult", "adsorb", "atlas_rows", "identify", "inflate", "make", "measure", "mesh", "read", "shipped_atlas",
           "relax", "tighten", "__version__"]


def measure(link, tau=1.0, smooth=False, rho_g_per_vertex=False):
    """The figures of `taut measure --json` of a Link (a dict), with the struts and kinks as arrays."""
    return link.measure(tau=tau, smooth=smooth, rho_g_per_vertex=rho_g_per_vertex)


class TightenResult:
    """What taut.tighten returns: the final link (tube radius 1/2, as final.vect), the summary
    (the fields of summary.json) and the per-step log (numpy arrays: stage, step, ropelength,
    residual, thickness, length, cpu_seconds, step_size, struts, kinks)."""

    def __init__(self, link, summary, log):
        self.link = link
        self.summary = summary
        self._log = log
        self._columns = None

    @property
    def log(self):
        """The per-step log: a dict of numpy arrays (made on first use)."""
        if self._columns is None:
            self._columns = self._log.columns()
        return self._columns

    ropelength = property(lambda self: self.summary["ropelength"], doc="Rop_p of the final polygon")
    residual = property(lambda self: self.summary["residual"], doc="the first-order residual at the end")
    steps = property(lambda self: self.summary["steps"], doc="accepted steps of the whole run")
    termination = property(lambda self: self.summary["termination"], doc="converged, stalled, max_steps, ...")
    stages = property(lambda self: self.summary["stages"], doc="the per-stage records")

    @property
    def converged(self):
        """True when the run ended critical (not merely slowed)."""
        return self.termination == "converged"

    def __repr__(self):
        return "<taut.TightenResult: Rop_p {:.6f}, residual {:.2e}, {} steps, {}>".format(
            self.ropelength, self.residual, self.steps, self.termination)


def tighten(link, progress=None, **options):
    """Tightens a Link with the pipeline of `taut tighten` (the same defaults and strategy).

    progress, if given, is called after every accepted step with a dict (stage, step, ropelength,
    residual, thickness, struts, kinks, cpu_seconds); returning False stops the run. Ctrl-C stops
    it with KeyboardInterrupt. Options, named as the CLI's flags with underscores: method
    ('auto', 'gradient', 'newton'), coarsen ('auto' or K), resolution, refine (list),
    stage_time_limit, tau, stop_residual, plateau_window, plateau_tolerance, max_steps,
    time_limit, kink_tolerance, max_step, min_step, equilateral, nonmonotone.
    """
    if isinstance(link, str):
        link = make(link)
    return TightenResult(*_tighten(link, progress, **options))
