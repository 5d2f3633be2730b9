"""Simulate and diagnose rolling-element bearing vibration, on a Rust core.

Units are SI unless a name says otherwise: seconds, metres, newtons, m/s², hertz
(``fs``, ``*_hz``), revolutions per minute (``rpm``) and degrees (``*_deg``). Signals
are float64 NumPy arrays; a 2-D array is a batch with one signal per row, processed in
parallel (the GIL is released), with results identical to row-by-row calls.

Bad input raises ``ValueError`` (a value out of range, NaN or infinite samples, an
empty signal), ``TypeError`` (a wrong type or dtype) or ``OSError`` (a file problem),
with the message of the Rust error, which names the parameter and the value.

Functions:

* :func:`simulate` – one simulated run (time, accelerations, shaft angle and its ``meta``
  JSON).
* :func:`diagnose` – the graded diagnosis of a record (as ``examples/diagnose.rs --json``).
* :func:`envelope_spectrum` – band-pass, Hilbert envelope, amplitude spectrum.
* :func:`fault_frequencies` – FTF, BPFO, BPFI, BSF of a bearing at a speed.
* :func:`butter`, :func:`sosfiltfilt`, :func:`hilbert` – ``scipy.signal``'s signatures
  and results.
* :func:`read_record` – one signal from a ``.npz``/``.npy``/``.wav``/``.csv``/``.mat`` file.
* :mod:`bearing_vibration.dataset` – reproducible labelled datasets, on one machine or a
  Dask cluster.
"""

from __future__ import annotations

import json
import operator
import os
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _native

__version__: str = _native.__version__

__all__ = [
    "dataset",
    "__version__",
    "butter",
    "diagnose",
    "envelope_spectrum",
    "fault_frequencies",
    "hilbert",
    "read_record",
    "simulate",
    "sosfiltfilt",
]

Bearing = Union[str, Mapping[str, float]]
"""A designation of the catalogue (``bearing_kinematics::catalogue``: ``"6205"``,
``"6203"``, ``"NSK 6205 DDU"``, ``"FAG 6203"``, ``"6204"``, ``"LDK UER204"``, ``"N204"``,
``"NJ204"``, and their aliases; an unknown one raises ``ValueError`` naming them) or a
geometry dict ``{"n_balls": 9, "ball_diameter_m": 7.94e-3, "pitch_diameter_m": 39.04e-3,
"contact_angle_deg": 0}`` for any other bearing."""


def _real_array(x: Any, name: str) -> np.ndarray:
    """``x`` as a float64 array: bool, integer and float data are converted by value
    (no copy when ``x`` already is native float64); complex, string and object data
    raise ``TypeError``."""
    a = np.asarray(x)
    if a.dtype.kind in "biuf":
        return np.asarray(a, dtype=np.float64)
    if a.dtype.kind == "c":
        raise TypeError(f"`{name}` must be real, got complex dtype {a.dtype}")
    raise TypeError(f"`{name}` must hold numbers, got dtype {a.dtype}")


_MAX_COUNT = 2**63 - 1


def _count(value: Any, name: str, minimum: int = 0) -> int:
    """An integer in ``[minimum, 2**63)`` (``TypeError`` for a non-integer, ``ValueError``
    outside)."""
    try:
        v = operator.index(value)
    except TypeError:
        raise TypeError(f"`{name}` must be an integer, got {type(value).__name__}") from None
    if not minimum <= v <= _MAX_COUNT:
        raise ValueError(f"`{name}` = {v} must be in [{minimum}, 2**63)")
    return v


def _signals(x: Any, name: str = "x") -> np.ndarray:
    """A 1-D signal or a 2-D batch (one signal per row) as float64."""
    a = _real_array(x, name)
    if a.ndim not in (1, 2):
        raise ValueError(
            f"`{name}` must be 1-D (one signal) or 2-D (one signal per row), "
            f"got {a.ndim}-D with shape {a.shape}"
        )
    return a


def _along_last(x: np.ndarray, axis: int, name: str) -> Tuple[np.ndarray, Tuple[int, ...]]:
    """``x`` with ``axis`` moved last, as a 1-D signal or a 2-D batch, and the moved shape."""
    if x.ndim == 0:
        raise ValueError(f"`{name}` must have at least one dimension, got a scalar")
    try:
        ax = operator.index(axis)
    except TypeError:
        raise TypeError(f"`axis` must be an integer, got {type(axis).__name__}") from None
    if not -x.ndim <= ax < x.ndim:
        raise ValueError(f"`axis` = {ax} is out of range for `{name}` with {x.ndim} dimension(s)")
    moved = np.moveaxis(x, ax, -1)
    flat = moved if moved.ndim == 1 else moved.reshape(-1, moved.shape[-1])
    return flat, moved.shape


def _json_default(v: Any) -> Any:
    if isinstance(v, np.generic):
        return v.item()
    raise TypeError(f"{type(v).__name__} is not a number, string or list")


# ---------------------------------------------------------------------------------------
# Simulation and diagnosis
# ---------------------------------------------------------------------------------------


def simulate(
    *,
    bearing: str = "6205",
    faults: Sequence[Mapping[str, Any]] = (),
    rpm: Optional[float] = None,
    rpm_end: Optional[float] = None,
    load_n: Optional[float] = None,
    slip_percent: Optional[float] = None,
    duration_s: float = 1.0,
    fs: Optional[float] = None,
    seed: int = 0,
    oversampling: Optional[int] = None,
    rtol: float = 1e-6,
    atol: float = 1e-12,
    preset: Optional[str] = None,
    cwru_size: float = 0.007,
    noise_snr_db: Optional[float] = None,
    noise_density: Optional[float] = None,
    no_noise: bool = False,
    background: Optional[str] = None,
    sensor_direction_deg: Optional[float] = None,
    rolling_elements: Optional[str] = None,
    ball_axis_wander_deg: Optional[float] = None,
    roughness_um: Optional[float] = None,
    diametral_clearance_um: Optional[float] = None,
    resonance_frequency_ratio: Optional[float] = None,
    resonance_axis_deg: Optional[float] = None,
    unbalance_g_mm: Optional[float] = None,
    misalignment_n: Optional[float] = None,
    misalignment_4x_n: Optional[float] = None,
    mains_pull_n: Optional[float] = None,
    mains_hz: float = 60.0,
) -> Dict[str, Any]:
    """Simulates one run of the bearing model.

    Args:
        bearing: model preset, ``"6205"`` (``"cwru_6205"``: SKF 6205-2RS, Hertz contacts),
            ``"6203"`` (``"cwru_6203"``: the fan end's SKF 6203-2RS) or ``"paper_table_i"``.
        faults: defects, any number, each a dict ``{"race": "outer" | "inner" | "ball",
            "defect_deg": 270, "shape": "edge_radius" | "rectangular" | "half_sine",
            "defect_length_m": 4e-3, "defect_depth_m": 0.4e-3, "edge_radius_m": 0.5e-3}``
            (and ``"ball": i``, the 0-based index of the ball, for a ball defect; default
            0); only ``race`` and ``defect_deg`` are required (the sizes default to the
            paper's Table I spall). ``defect_deg`` (0° = +x, 90° = top, 270° = bottom,
            the load zone) is the fixed position on the outer race, the position at
            ``t = 0`` on the inner race (which turns with the shaft), and on a ball the
            direction the defect faces at ``t = 0`` (0° = towards the outer race, 180° =
            towards the inner race). Empty: a healthy bearing. With ``preset="cwru_rig"``
            a fault without ``"shape"`` is the EDM pit of ``cwru_size`` inches (its sizes
            then cannot be given).
        rpm: shaft speed in rpm (default: the preset's, 1797); the start speed with
            ``rpm_end``.
        rpm_end: speed in rpm at the end of the run: a linear ramp from ``rpm`` at
            ``t = 0`` to ``rpm_end`` at ``duration_s``. ``None``: constant speed.
        load_n: radial load in N, acting downwards (default: the preset's).
        slip_percent: random slip of the rolling elements, rms in percent of the cage
            speed, in [0, 10] (the literature's 1-2 % typical; 0 = none). ``None``: 0,
            and with ``preset="cwru_rig"`` the rig's identified slip (the CLI's default
            ``--slip``).
        duration_s: simulated time in s, from rest in static equilibrium.
        fs: output sample rate in Hz (``None``: 20 kHz; 12 kHz with ``cwru_rig``).
        seed: seed of the slip and of the sensor noise (same seed, same record to the
            last bit).
        oversampling: the model is sampled at ``oversampling * fs`` and anti-alias
            decimated to ``fs``; ``None`` = the smallest factor reaching 160 kHz.
        rtol, atol: tolerances of the Dormand-Prince 5(4) integrator (state in m, m/s, rad).
        preset: ``None`` (the model preset ``bearing``, a rigid housing) or
            ``"cwru_rig"``: the CWRU drive end at 0 HP (6205, its estimated 45 N load,
            1797 rpm unless ``rpm``) with its housing, resonance chain and accelerometer,
            and by default white noise of ``1797_Normal``'s RMS on the sensor channel, as
            ``cargo run --example simulate -- --preset cwru_rig``; ``"cwru_rig_fe"``: the
            rig's fan end the same way (6203, its estimated 35 N load, the fan-end
            housing, resonances and accelerometer, noise of ``1797_Normal`` FE's RMS),
            whose channel is ``"FE"``.
        cwru_size: ``cwru_rig``: width in inches of the EDM pit of the faults without a
            ``shape`` (CWRU: 0.007, 0.014, 0.021).
        noise_snr_db: ``cwru_rig``: sensor noise at this SNR in dB relative to the
            simulated sensor signal's RMS, instead of the preset's noise.
        noise_density: ``cwru_rig``: white sensor noise of this density in (m/s²)/√Hz up
            to ``fs/2``, instead of the preset's noise.
        no_noise: ``cwru_rig``: no noise on the sensor channel.
        background: ``cwru_rig``: ``"FILE.npz[:KEY]"``, a healthy recording in g (key
            ``DE`` by default; its rate from a CWRU-style name, e.g. ``1797_Normal``: 48
            kHz, resampled to ``fs``) added to the sensor channel.
        sensor_direction_deg: ``cwru_rig``: the accelerometer's measuring direction in
            degrees (0 = +x = 3:00, 90 = 12:00; ``None``: vertical, CWRU's drive-end
            sensor), as the CLI's ``--sensor-direction-deg``.
        rolling_elements: ``"inertial"`` (``None``: the default, one radial degree of
            freedom per ball) or ``"quasi_static"``: massless balls, each its two Hertz
            contacts in series (several times faster; the CLI's ``--quasi-static``).
        ball_axis_wander_deg: the rms latitude of a ball pit against the rolling track,
            degrees, the balls' wandering spin axis (``None``: 0, a fixed axis; a pit then
            strikes at every turn; ``docs/model.md`` §17), as the CLI's
            ``--ball-axis-wander-deg``.
        roughness_um: the rms roughness of both races and every ball, µm: seeded random
            surface profiles (``None``: 0, smooth; ``docs/model.md`` §18), so that a
            healthy bearing excites the structure by itself, as the CLI's
            ``--roughness-um``.
        diametral_clearance_um: the bearing's operating diametral clearance, µm
            (negative: preloaded, above the geometry's limit ``-0.001 D``; ``None``: the
            preset's, with ``preset="cwru_rig"`` its identified clearance, otherwise the
            geometry's), as the CLI's ``--diametral-clearance-um``.
        resonance_frequency_ratio: ``cwru_rig``, ``cwru_rig_fe``: the ratio in
            ``[0.2, 5]`` of the resonance links' natural frequencies across and along
            their principal axis (1: isotropic links; ``None``: the preset's, identified
            at the drive end, 1 at the fan end), as the CLI's
            ``--resonance-frequency-ratio``.
        resonance_axis_deg: ``cwru_rig``, ``cwru_rig_fe``: the direction of the
            resonance links' principal axis, degrees from +x (3:00) counter-clockwise
            (``None``: the preset's, identified at the drive end, 0 at the fan end), as
            the CLI's ``--resonance-axis-deg``.
        unbalance_g_mm: the rotor's unbalance, g·mm (ISO 21940-11; ``None``: 0): a force
            ``m e ω²`` turning with the shaft (``docs/model.md`` §19), as the CLI's
            ``--unbalance-g-mm``.
        misalignment_n: the amplitude of the shaft misalignment's 2× force, N (``None``:
            0), as ``--misalignment-n``; ``misalignment_4x_n`` its 4× force, N, as
            ``--misalignment-4x-n``.
        mains_pull_n: the motor's magnetic pull at twice ``mains_hz``, amplitude in N
            (``None``: 0), as ``--mains-pull-n``; ``mains_hz`` the mains frequency, Hz.
            The three forces' phases are drawn from ``seed``.

    Returns:
        ``{"t": s, "ax": m/s², "ay": m/s², "shaft_angle": rad, "meta": JSON str}`` – time,
        the inner race's horizontal and vertical (positive up) acceleration and the
        shaft angle (unwrapped, 0 at ``t = 0``), float64 arrays of equal length: the
        arrays of ``cargo run --example simulate -- --out x.npz``. ``meta`` holds every
        parameter, the fault label (``none``, ``outer``, ``inner``, ``ball``, or the
        races joined by ``+`` for several defects), the version, and under ``scenario``
        the same description of the run as the ``.npz``'s ``meta["scenario"]``. With a
        sensor (``cwru_rig``) also ``"sensor"``, the simulated sensor signal in m/s², and
        ``"DE"``, the measured sensor channel in g, shape ``(n, 1)`` like a CWRU file
        (the ``.npz``'s ``DE``; ``"FE"`` with ``cwru_rig_fe``, as ``meta["sensor_channel"]``
        says), and ``meta["measurement"]`` describes the chain.

    Raises:
        ValueError: a bad value, naming the parameter (e.g. ``noise_snr_db`` without a
            sensor, ``noise_density`` with ``noise_snr_db``, a negative ``cwru_size``).
        OSError: the ``background`` file cannot be read.
    """
    faults_json = json.dumps(list(faults), default=_json_default)
    q = None if oversampling is None else _count(oversampling, "oversampling", 1)
    t, ax, ay, shaft_angle, sensor, de, meta = _native.simulate(
        bearing,
        faults_json,
        rpm,
        rpm_end,
        load_n,
        slip_percent,
        duration_s,
        fs,
        _count(seed, "seed"),
        q,
        rtol,
        atol,
        preset=preset,
        cwru_size=cwru_size,
        noise_snr_db=noise_snr_db,
        noise_density=noise_density,
        no_noise=no_noise,
        background=background,
        sensor_direction_deg=sensor_direction_deg,
        rolling_elements=rolling_elements,
        ball_axis_wander_deg=ball_axis_wander_deg,
        roughness_um=roughness_um,
        diametral_clearance_um=diametral_clearance_um,
        resonance_frequency_ratio=resonance_frequency_ratio,
        resonance_axis_deg=resonance_axis_deg,
        unbalance_g_mm=unbalance_g_mm,
        misalignment_n=misalignment_n,
        misalignment_4x_n=misalignment_4x_n,
        mains_pull_n=mains_pull_n,
        mains_hz=mains_hz,
    )
    out = {"t": t, "ax": ax, "ay": ay, "shaft_angle": shaft_angle, "meta": meta}
    if sensor is not None:
        out["sensor"] = sensor
    if de is not None:
        out[json.loads(meta).get("sensor_channel", "DE")] = de.reshape(-1, 1)
    return out


def diagnose(
    x: Any,
    fs: float,
    rpm: Optional[float],
    bearing: Bearing = "6205",
    band: Optional[Tuple[float, float]] = None,
    prewhitening: str = "none",
    shaft_angle: Any = None,
    alpha: float = 1e-3,
) -> Union[Dict[str, Any], List[Dict[str, Any]]]:
    """Graded diagnosis (outer race, inner race, ball or none) of a vibration record.

    Args:
        x: the signal (any acceleration unit), 1-D, or 2-D with one signal per row.
        fs: sample rate in Hz.
        rpm: shaft speed in rpm; may be ``None`` when ``shaft_angle`` is given.
        bearing: catalogue designation (``"6205"``, ``"6203"``, ``"NJ204"``, ...; see
            ``Bearing``) or geometry dict (lengths in m, ``contact_angle_deg`` in degrees).
        band: fixed demodulation band ``(low_hz, high_hz)``; ``None`` = the kurtogram's.
        prewhitening: ``"none"`` (default), ``"cepstrum"`` (cepstrum pre-whitening,
            Borghesani et al. 2013) or ``"drs"`` (discrete/random separation, Antoni &
            Randall 2004), applied before the band selection; the CLI's ``--prewhitening``.
        shaft_angle: the shaft angle of every sample (rad, unwrapped, increasing; 1-D of
            the signals' length, shared by every row of a batch), e.g. ``simulate(...)``'s
            ``shaft_angle``: the record is then diagnosed over shaft orders, so that a
            run-up or a fluctuating speed is diagnosed as a constant one is
            (``domain`` is ``{"orders": {"samples_per_rev": R}}``, ``fault_frequencies``
            and every line's ``frequency_hz`` are in orders, ``rpm`` is the mean speed).
        alpha: family-wise false-alarm rate on stationary Gaussian noise (default 1e-3;
            the CLI's ``--alpha``): each fault family is called on a healthy,
            non-impulsive record with probability at most ``alpha``, and each family's
            evidence reports its ``p_value``.

    Returns:
        A dict with the keys of ``examples/diagnose.rs --json``: ``verdict``
        (``outer``/``inner``/``ball``/``none``), ``grade`` (``clear``/``probable``/
        ``not_diagnosable``), ``band`` (Hz), ``fault_frequencies`` (Hz), ``indicators``,
        ``filtered_kurtosis``, ``evidence`` (per family: harmonics and sidebands with
        levels in dB, thresholds and the family's ``p_value``), ``interference`` (the
        mains found, the lines discounted and the tonal-band decision ``tonal_band``), ``cyclostationarity``, ``summary``, ``sample_rate_hz``, ``rpm``; a list of them for a batch.
    """
    a = _signals(x)
    angle = None
    if shaft_angle is not None:
        angle = np.ascontiguousarray(_real_array(shaft_angle, "shaft_angle"))
        if angle.ndim != 1:
            raise ValueError(f"`shaft_angle` must be 1-D, got shape {angle.shape}")
    out = [
        json.loads(s)
        for s in _native.diagnose(a, fs, rpm, bearing, band, prewhitening, angle, alpha)
    ]
    return out if a.ndim == 2 else out[0]


def envelope_spectrum(
    x: Any,
    fs: float,
    band: Optional[Tuple[float, float]] = None,
    order: int = 4,
) -> Tuple[np.ndarray, np.ndarray]:
    """Envelope spectrum: zero-phase Butterworth band-pass (prototype ``order``, edges
    ``band = (low_hz, high_hz)`` in Hz; ``None`` = no filter), Hilbert envelope, its
    mean removed, periodic Hann window, one-sided amplitude spectrum scaled so that a
    modulation of amplitude A in the envelope reads A.

    Args:
        x: the signal, 1-D, or 2-D with one signal per row.
        fs: sample rate in Hz.

    Returns:
        ``(f, amplitude)``: frequencies in Hz (``k fs / n``, ``k = 0..n//2``) and the
        amplitudes in the signal's unit, one row per signal for a batch.
    """
    return _native.envelope_spectrum(_signals(x), fs, band, _count(order, "order", 1))


def fault_frequencies(bearing: Bearing = "6205", rpm: float = 1797.0) -> Dict[str, float]:
    """Kinematic fault frequencies in Hz at ``rpm``: ``shaft``, ``ftf`` (cage), ``bpfo``,
    ``bpfi``, ``bsf`` (ball spin) and ``two_bsf``.

    ``bearing`` is a catalogue designation (``"6205"``, ``"6203"``, ``"NJ204"``, ...; see
    ``Bearing``) or a geometry dict.
    """
    return json.loads(_native.fault_frequencies(bearing, rpm))


def read_record(path: Union[str, "os.PathLike[str]"], key: Optional[str] = None) -> np.ndarray:
    """Reads one signal (float64) from a file, the reader chosen by its extension: the array ``key``
    of a ``.npz`` (default ``"DE"``, as in the CWRU records), a ``.npy`` (the 1-D array, or
    column ``key`` of a 2-D one), channel ``key`` of a ``.wav`` (default 0; integer PCM is
    scaled to [-1, 1)), column ``key`` of a ``.csv`` (header name or index, default 0), a
    variable or struct field of a MATLAB ``.mat`` (e.g. ``"DE"`` for CWRU's ``X097_DE_time``).
    """
    return _native.read_record(os.fspath(path), None if key is None else str(key))


# ---------------------------------------------------------------------------------------
# scipy.signal-compatible filters
# ---------------------------------------------------------------------------------------

_BTYPES = {
    "band": "bandpass", "bandpass": "bandpass", "pass": "bandpass", "bp": "bandpass",
    "bs": "bandstop", "bandstop": "bandstop", "bands": "bandstop", "stop": "bandstop",
    "l": "lowpass", "low": "lowpass", "lowpass": "lowpass", "lp": "lowpass",
    "high": "highpass", "highpass": "highpass", "h": "highpass", "hp": "highpass",
}  # fmt: skip


def butter(
    N: int,
    Wn: Union[float, Sequence[float]],
    btype: str = "low",
    analog: bool = False,
    output: str = "sos",
    fs: Optional[float] = None,
) -> Union[np.ndarray, Tuple[np.ndarray, np.ndarray]]:
    """Digital Butterworth filter design, as ``scipy.signal.butter``.

    Args:
        N: prototype order (band filters have order ``2 N``), 1..24.
        Wn: cut-off (low/high-pass) or ``[low, high]`` edges (band-pass/stop): in Hz if
            ``fs`` is given, else as a fraction of the Nyquist frequency, in (0, 1).
        btype: ``'lowpass'``, ``'highpass'``, ``'bandpass'``, ``'bandstop'`` or SciPy's
            aliases (``'low'``, ``'band'``, ...).
        analog: only ``False`` (digital) is supported.
        output: ``'sos'`` (the default here: SciPy's default is ``'ba'``, whose
            polynomials lose accuracy at high orders) or ``'ba'`` (the sections'
            product).
        fs: sample rate in Hz.

    Returns:
        ``sos``, an ``(n_sections, 6)`` array equal to SciPy's, or ``(b, a)``.
    """
    if analog:
        raise NotImplementedError("analog filters are not supported (analog=True)")
    if output not in ("sos", "ba"):
        raise NotImplementedError(f"output={output!r} is not supported (use 'sos' or 'ba')")
    kind = _BTYPES.get(btype) if isinstance(btype, str) else None
    if kind is None:
        raise ValueError(f"`btype` = {btype!r} is not a Butterworth band type ({sorted(_BTYPES)})")
    edges = np.atleast_1d(_real_array(Wn, "Wn")).ravel()
    if edges.size not in (1, 2):
        raise ValueError(f"`Wn` must hold 1 or 2 frequencies, got {edges.size}")
    two = kind in ("bandpass", "bandstop")
    if (edges.size == 2) != two:
        raise ValueError(f"btype {kind!r} needs {'2 edges' if two else '1 cut-off'} in `Wn`")
    # fs=None: Wn is normalised to Nyquist, i.e. given in Hz at fs = 2.
    rate = 2.0 if fs is None else float(fs)
    high = float(edges[1]) if two else None
    sos = _native.butter_sos(_count(N, "N", 1), kind, float(edges[0]), high, rate)
    if output == "sos":
        return sos
    b, a = np.array([1.0]), np.array([1.0])
    for row in sos:
        b, a = np.polymul(b, row[:3]), np.polymul(a, row[3:])
    # An odd order's first-order section adds exact trailing zeros: keep order + 1 terms.
    order = _count(N, "N", 1) * (2 if two else 1)
    return b[: order + 1], a[: order + 1]


def sosfiltfilt(
    sos: Any,
    x: Any,
    axis: int = -1,
    padtype: Optional[str] = "odd",
    padlen: Optional[int] = None,
) -> np.ndarray:
    """Zero-phase forward-backward filtering, as ``scipy.signal.sosfiltfilt``.

    Args:
        sos: ``(n_sections, 6)`` second-order sections (e.g. from :func:`butter`).
        x: signal(s), any number of dimensions; filtered along ``axis``.
        padtype: ``'odd'``, ``'even'``, ``'constant'`` or ``None`` (no extension).
        padlen: extension length (default SciPy's ``3 (2 n_sections + 1 - ...)``).

    Returns:
        The filtered array, float64, of ``x``'s shape.
    """
    s = _real_array(sos, "sos")
    if s.ndim != 2 or s.shape[1] != 6:
        raise ValueError(f"`sos` must have shape (n_sections, 6), got {s.shape}")
    if padtype not in ("odd", "even", "constant", None):
        raise ValueError(f"`padtype` = {padtype!r} must be 'odd', 'even', 'constant' or None")
    a = _real_array(x, "x")
    flat, shape = _along_last(a, axis, "x")
    if padtype is None:
        y = _native.sosfiltfilt(s, flat, 0)
    elif padtype == "odd":
        pad = None if padlen is None else _count(padlen, "padlen")
        y = _native.sosfiltfilt(s, flat, pad)
    else:
        edge = _native.default_padlen(s) if padlen is None else _count(padlen, "padlen")
        n = flat.shape[-1]
        if n <= edge:
            raise ValueError(
                f"`x` has {n} samples along axis {axis} but padlen = {edge} needs more"
            )
        if padtype == "even":
            ext = np.concatenate(
                (flat[..., edge:0:-1], flat, flat[..., -2 : -(edge + 2) : -1]), axis=-1
            )
        else:
            ones = np.ones(flat.shape[:-1] + (edge,))
            ext = np.concatenate(
                (flat[..., :1] * ones, flat, flat[..., -1:] * ones), axis=-1
            )
        y = _native.sosfiltfilt(s, np.ascontiguousarray(ext), 0)
        y = y[..., edge : edge + n] if edge > 0 else y
    return np.moveaxis(np.asarray(y).reshape(shape), -1, axis)


def hilbert(x: Any, N: Optional[int] = None, axis: int = -1) -> np.ndarray:
    """Analytic signal ``x + i H[x]`` by FFT, as ``scipy.signal.hilbert``.

    Args:
        x: real signal(s), any number of dimensions; transformed along ``axis``.
        N: FFT length: ``x`` is cut or zero-padded to ``N`` samples (default its length).

    Returns:
        complex128 array, of ``x``'s shape with ``N`` samples along ``axis``.
    """
    a = _real_array(x, "x")
    flat, shape = _along_last(a, axis, "x")
    n = flat.shape[-1]
    if N is not None:
        N = _count(N, "N", 1)
        if N < n:
            flat = flat[..., :N]
        elif N > n:
            flat = np.concatenate((flat, np.zeros(flat.shape[:-1] + (N - n,))), axis=-1)
        shape = shape[:-1] + (N,)
    y = _native.hilbert(flat)
    return np.moveaxis(np.asarray(y).reshape(shape), -1, axis)

from . import dataset  # noqa: E402  (the submodule, after the names it uses)
