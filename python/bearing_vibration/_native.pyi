"""Type stubs of the Rust extension ``bearing_vibration._native`` (PyO3, abi3).

Arrays are float64 NumPy arrays, 1-D (one signal) or 2-D (one signal per row); units as
in :mod:`bearing_vibration`. Users call the documented wrappers in
``bearing_vibration``; these functions take their already-normalised arguments.
"""

from typing import Any, List, Mapping, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

_F64 = npt.NDArray[np.float64]
_Bearing = Union[str, Mapping[str, float]]

__version__: str

def butter_sos(
    order: int, btype: str, low_hz: float, high_hz: Optional[float], fs: float
) -> _F64: ...
def default_padlen(sos: _F64) -> int: ...
def sosfiltfilt(sos: _F64, x: _F64, padlen: Optional[int] = None) -> _F64: ...
def hilbert(x: _F64) -> npt.NDArray[np.complex128]: ...
def envelope_spectrum(
    x: _F64, fs: float, band: Optional[Tuple[float, float]] = None, order: int = 4
) -> Tuple[_F64, _F64]: ...
def fault_frequencies(bearing: _Bearing, rpm: float) -> str: ...
def diagnose(
    x: _F64,
    fs: float,
    rpm: Optional[float],
    bearing: _Bearing,
    band: Optional[Tuple[float, float]] = None,
    prewhitening: str = "none",
    shaft_angle: Optional[_F64] = None,
    alpha: float = 1e-3,
) -> List[str]: ...
def simulate(
    bearing: str,
    faults_json: str,
    rpm: Optional[float],
    rpm_end: Optional[float],
    load_n: Optional[float],
    slip_percent: Optional[float],
    duration_s: float,
    fs: Optional[float],
    seed: int,
    oversampling: Optional[int],
    rtol: float,
    atol: float,
    # the keyword options of ``bearing_vibration.simulate`` (``preset`` to ``mains_hz``),
    # passed through by name with their defaults there: one list, in the wrapper
    **options: Any,
) -> Tuple[_F64, _F64, _F64, _F64, Optional[_F64], Optional[_F64], str]: ...
def read_record(path: str, key: Optional[str] = None) -> _F64: ...
def dataset_info(source: str, kind: str) -> str: ...
def dataset_generate(
    source: str,
    kind: str,
    out_dir: str,
    task: Optional[Tuple[int, int]] = None,
    shards: Optional[List[int]] = None,
    progress: bool = True,
) -> str: ...
def dataset_finalize(source: str, kind: str, out_dir: str) -> bool: ...
