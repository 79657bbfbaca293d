"""Coverage of the phase-wise bootstrap intervals over synthetic walker recordings.

A coverage study records ``reps`` independent walks of a walker with known
multipliers (:func:`symgait.walkers.record.record_batch`: a process-noise kick
after each heel strike, measurement noise on every sample), runs the gait
pipeline on each (strides cut at the heel strikes, the state read at one phase,
:func:`~symgait.gait.phasewise.phase_multipliers`) and counts how often the
interval of the largest modulus holds the truth: the largest modulus of the
walker's exact stride Jacobian (algorithmic differentiation of the stride map,
:mod:`symgait.walkers.poincare`), never an estimate.

Two designs (:data:`DESIGNS`):

``section2d``
    The simplest walker, channels ``theta, thetadot`` at phase 100 (just before
    heel strike).  Its impact depends on the stance angle and velocity before
    the strike only, so that pair is closed under the stride map: an exact 2-D
    Markov chain whose multipliers are the non-zero pair of the 4x4 stride
    Jacobian (the other two are exactly 0).  At other phases the same two
    channels are not closed (the kick of ``phi, phidot`` enters): from 3000
    noise-free strides they give 0.605 (phase 0) and 0.599 (phase 50) against
    the exact 0.589, and 0.590 at phase 100.  The pre-impact pair is nearly
    collinear (correlation 0.9988), so measurement noise must be small against
    the weak direction: at 1/30 of the process noise the 3000-stride estimate
    falls to 0.55 and at 1/10 coverage collapses (0.53); the design uses 1/300.
``compass4d``
    The compass walker's 4 coordinates at phase 50, the state whose 90%
    intervals under-cover at short records (docs/gait.md).

:func:`coverage_over_seeds` repeats a study over seeds and pools them, with
exact (Clopper-Pearson) binomial intervals of the observed coverage
(:func:`binomial_interval`): the registered checks compare the level with
those, pooled and per seed, so no verdict rests on one seed.

Examples
--------
>>> st = coverage_study("section2d", strides=12, reps=3, seed=1)
>>> round(st.truth, 4), st.reps, st.strides, 0.0 <= st.coverage <= 1.0
(0.5891, 3, 12, True)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from symgait.results import Result

#: Level, resamples and estimator of every coverage study.
LEVEL, N_BOOT, METHOD = 0.90, 200, "vaah"
#: Designs: walker, channels (None: the walker's 4 coordinates), phase (percent), sampling
#: rate (per time unit of the model), measurement and per-stride process noise SDs.  The
#: process noise keeps the walkers in their linear regime (the compass walker's nonlinearity
#: adds about +0.02 to the largest modulus at its default 1e-3), so the exact multipliers of the
#: linearised stride map are the truth.
DESIGNS = {
    "section2d": {"model": "simplest", "channels": ("theta", "thetadot"), "phase": "100",
                  "rate": 25.0, "noise": 1e-7, "process_noise": 3e-5},
    "compass4d": {"model": "compass", "channels": None, "phase": "50",
                  "rate": 100.0, "noise": 1e-5, "process_noise": 1e-4},
}


@dataclass(frozen=True)
class CoverageStudy(Result):
    """Coverage of the interval of the largest modulus over repeated recordings.

    Attributes
    ----------
    design : str
        Key of :data:`DESIGNS`.
    truth : float
        Largest modulus of the exact stride Jacobian.
    reps, strides : int
        Recordings and strides per recording.
    hits : int
        Intervals holding the truth.
    coverage : float
        Fraction of intervals holding the truth (``hits / reps``).
    above, below : float
        Fractions of intervals lying entirely above / below it.
    mean_estimate, sd_estimate : float
        Mean and SD of the point estimates over the recordings.
    mean_width : float
        Mean interval width.
    level : float
        Interval level.

    Examples
    --------
    >>> st = coverage_study("compass4d", strides=12, reps=2, seed=3)
    >>> st.design, round(st.truth, 4), st.coverage_se > 0
    ('compass4d', 0.58, True)
    """

    design: str
    truth: float
    reps: int
    strides: int
    hits: int
    coverage: float
    above: float
    below: float
    mean_estimate: float
    sd_estimate: float
    mean_width: float
    level: float

    @property
    def coverage_se(self) -> float:
        """Binomial standard error of the coverage at the nominal level."""
        return math.sqrt(self.level * (1 - self.level) / self.reps)

    @property
    def mean_se(self) -> float:
        """Standard error of the mean estimate."""
        return self.sd_estimate / math.sqrt(self.reps)

    def describe(self) -> str:
        """One line: the design and what was found."""
        d = DESIGNS[self.design]
        chans = ",".join(d["channels"]) if d["channels"] else "its 4 coordinates"
        return (f"{100 * self.level:.0f}% bias-corrected interval of max |multiplier| over "
                f"{self.reps} {d['model']}-walker recordings of {self.strides} strides "
                f"({chans} at phase {d['phase']}%, process noise {d['process_noise']:g}, "
                f"measurement noise {d['noise']:g}): exact {self.truth:.4f}, coverage "
                f"{self.coverage:.3f}, {100 * self.above:.1f}% of intervals above it and "
                f"{100 * self.below:.1f}% below, mean estimate {self.mean_estimate:.4f}")


def walker_recording_states(r, phases: str, derivatives: bool = False, channels=None):
    """Phase states of a :class:`~symgait.walkers.record.WalkerRecording` at its heel strikes.

    Parameters
    ----------
    r : WalkerRecording
        The recording.
    phases : str
        Phases (``"0:100:10"``).
    derivatives : bool
        Append Savitzky-Golay derivatives.
    channels : sequence of str, optional
        Channels (default: the walker's 4 coordinates).

    Returns
    -------
    PhaseStates

    Examples
    --------
    >>> from symgait.walkers.record import record_batch
    >>> r = record_batch("compass", 5, 100.0, seed=0)[0]
    >>> walker_recording_states(r, "0,50").states.shape
    (2, 5, 4)
    """
    from symgait.gait.recording import Recording
    from symgait.gait.strides import cut_strides, phase_states

    names = channels or r.names[:4]
    rec = Recording(r.time, r.data, r.names).select(list(names))
    return phase_states(rec, cut_strides(r.events), phases, derivatives=derivatives)


def coverage_study(design: str, strides: int, reps: int, seed: int = 11) -> CoverageStudy:
    """Record ``reps`` walks of ``design``, estimate, count the intervals holding the truth.

    The recordings' states at the design's phase are stacked (recordings in
    place of phases) into one vectorised
    :func:`~symgait.gait.phasewise.phase_multipliers` call with independent
    bootstrap draws per recording (``common_draws=False``).

    Parameters
    ----------
    design : {"section2d", "compass4d"}
        Key of :data:`DESIGNS`.
    strides : int
        Strides per recording.
    reps : int
        Recordings.
    seed : int
        Seed of the recordings (and, through ``1000 seed + 1``, of the bootstrap).

    Returns
    -------
    CoverageStudy

    Examples
    --------
    >>> coverage_study("section2d", strides=12, reps=2).strides
    12
    """
    from symgait.gait.phasewise import phase_multipliers
    from symgait.walkers.record import record_batch

    d = DESIGNS[design]
    recs = record_batch(d["model"], strides, d["rate"], d["noise"],
                        process_noise=d["process_noise"], reps=reps, seed=seed)
    truth = float(np.max(np.abs(recs[0].stride_multipliers)))
    per_rec = [walker_recording_states(r, d["phase"], channels=d["channels"]).states[0]
               for r in recs]                                              # (M, dim) each
    m = min(len(s) for s in per_rec)
    X = np.stack([s[:m] for s in per_rec])                                # (reps, M, dim)
    # bootstrap generators [boot_seed, r]: not the recordings' [seed, r, 0] (numpy's seed
    # sequences ignore trailing zeros, so [seed, r] would replay recording r's kicks)
    boot_seed = (1000 * seed + 1) % 2**32
    res = phase_multipliers(X, METHOD, n_boot=N_BOOT, level=LEVEL, seed=boot_seed,
                            common_draws=False)
    lo, hi = res.max_abs_interval[:, 0], res.max_abs_interval[:, 1]
    inside = (lo <= truth) & (truth <= hi)
    return CoverageStudy(design, truth, int(reps), int(m), int(inside.sum()), float(inside.mean()),
                         float(np.mean(lo > truth)), float(np.mean(hi < truth)),
                         float(np.mean(res.max_abs)), float(np.std(res.max_abs, ddof=1)),
                         float(np.mean(hi - lo)), LEVEL)


def binomial_interval(hits: int, n: int, confidence: float = 0.99) -> tuple[float, float]:
    """Exact (Clopper-Pearson) interval of a coverage rate from ``hits`` of ``n`` recordings.

    Parameters
    ----------
    hits, n : int
        Intervals holding the truth, and recordings.
    confidence : float
        Confidence of the interval.

    Returns
    -------
    tuple of float
        ``(lo, hi)``.

    Examples
    --------
    >>> lo, hi = binomial_interval(90, 100)
    >>> round(lo, 3), round(hi, 3)
    (0.798, 0.962)
    """
    from scipy.stats import binomtest

    ci = binomtest(int(hits), int(n)).proportion_ci(confidence_level=confidence, method="exact")
    return float(ci.low), float(ci.high)


@dataclass(frozen=True)
class SeedsStudy(Result):
    """One coverage study per seed, pooled, with exact binomial intervals.

    Attributes
    ----------
    studies : tuple of CoverageStudy
        One per seed (each ``reps`` recordings).
    seeds : tuple of int
        The seeds.
    confidence : float
        Confidence of the binomial intervals.
    hits, n : int
        Pooled: intervals holding the truth, and recordings.
    coverage : float
        Pooled coverage ``hits / n``.
    interval : tuple of float
        Exact binomial interval of the pooled coverage.
    seed_intervals : numpy.ndarray, shape (S, 2)
        Exact binomial interval of each seed's coverage.
    above : float
        Pooled fraction of intervals lying entirely above the truth.
    mean_estimate, mean_se : float
        Pooled mean point estimate and its standard error.

    Examples
    --------
    >>> st = coverage_over_seeds("section2d", strides=12, reps=3, seeds=(1, 2))
    >>> st.n, len(st.seed_intervals), st.interval[0] <= st.coverage <= st.interval[1]
    (6, 2, True)
    """

    studies: tuple
    seeds: tuple
    confidence: float
    hits: int
    n: int
    coverage: float
    interval: tuple
    seed_intervals: np.ndarray
    above: float
    mean_estimate: float
    mean_se: float

    @property
    def truth(self) -> float:
        """The exact largest modulus (the same for every seed)."""
        return self.studies[0].truth

    @property
    def level(self) -> float:
        """The nominal level of the bootstrap intervals."""
        return self.studies[0].level

    def seeds_excluding(self, value: float) -> int:
        """Seeds whose binomial interval does not contain ``value``.

        Parameters
        ----------
        value : float
            A coverage level in [0, 1] (e.g. :attr:`level`).

        Returns
        -------
        int
            Number of seeds, 0 to ``len(seeds)``, whose exact binomial interval in
            :attr:`seed_intervals` lies entirely above or below ``value``.
        """
        lo, hi = self.seed_intervals[:, 0], self.seed_intervals[:, 1]
        return int(np.sum((value < lo) | (value > hi)))

    def describe(self) -> str:
        """One line: the design, the pooled and per-seed coverage."""
        s0 = self.studies[0]
        d = DESIGNS[s0.design]
        chans = ",".join(d["channels"]) if d["channels"] else "its 4 coordinates"
        per = ", ".join(f"{st.coverage:.2f}" for st in self.studies)
        lo, hi = self.interval
        return (f"{100 * self.level:.0f}% bias-corrected interval of max |multiplier| over "
                f"{len(self.seeds)} seeds x {s0.reps} {d['model']}-walker recordings of "
                f"{s0.strides} strides ({chans} at phase {d['phase']}%, process noise "
                f"{d['process_noise']:g}, measurement noise {d['noise']:g}): exact "
                f"{self.truth:.4f}, coverage {self.coverage:.3f} "
                f"({100 * self.confidence:g}% binomial interval [{lo:.3f}, {hi:.3f}]; per seed "
                f"{per}), {100 * self.above:.1f}% of intervals above the exact value, mean "
                f"estimate {self.mean_estimate:.4f}")


def coverage_over_seeds(design: str, strides: int, reps: int, seeds, *,
                        confidence: float = 0.99) -> SeedsStudy:
    """:func:`coverage_study` for each seed, pooled, with exact binomial intervals.

    Parameters
    ----------
    design : {"section2d", "compass4d"}
        Key of :data:`DESIGNS`.
    strides, reps : int
        Strides per recording and recordings per seed.
    seeds : iterable of int
        Seeds (each an independent set of recordings and bootstrap draws).
    confidence : float
        Confidence of the binomial intervals (:func:`binomial_interval`).

    Returns
    -------
    SeedsStudy

    Examples
    --------
    >>> coverage_over_seeds("compass4d", strides=12, reps=2, seeds=(1, 2)).n
    4
    """
    seeds = tuple(int(s) for s in seeds)
    studies = tuple(coverage_study(design, strides, reps, seed=s) for s in seeds)
    hits, n = sum(st.hits for st in studies), sum(st.reps for st in studies)
    mean = sum(st.mean_estimate * st.reps for st in studies) / n
    ss = sum((st.reps - 1) * st.sd_estimate**2 + st.reps * (st.mean_estimate - mean) ** 2
             for st in studies)
    return SeedsStudy(studies, seeds, float(confidence), int(hits), int(n), hits / n,
                      binomial_interval(hits, n, confidence),
                      np.array([binomial_interval(st.hits, st.reps, confidence)
                                for st in studies]),
                      sum(st.above * st.reps for st in studies) / n, float(mean),
                      math.sqrt(ss / (n - 1) / n))
