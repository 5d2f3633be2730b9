"""Writes the MATLAB .mat fixtures of tests/io_mat.rs with SciPy (the independent
reference) and the expected arrays next to them in mat_expected.npz.
Run from this folder: python3 make_mat_fixtures.py  (needs numpy, scipy, h5py)."""
import numpy as np
import h5py
from scipy.io import savemat

rng = np.random.default_rng(13)
v = np.array([0.5, -1.25, 3.0, 1e-3])

# A plain array (one variable, double, column vector as CWRU and MFPT store signals).
savemat('plain.mat', {'x': v.reshape(-1, 1)})

# Every real numeric class, as a row (MATLAB's default for savemat's 1-D arrays).
savemat('types.mat', {
    'x_double': v,
    'x_single': v.astype(np.float32),
    'x_int8': np.array([-128, -1, 0, 127], dtype=np.int8),
    'x_uint8': np.array([0, 255, 7], dtype=np.uint8),
    'x_int16': np.array([-32768, -1, 0, 1000, 32767], dtype=np.int16),
    'x_uint16': np.array([0, 65535], dtype=np.uint16),
    'x_int32': np.array([-2**31, 5], dtype=np.int32),
    'x_uint32': np.array([2**32 - 1, 3], dtype=np.uint32),
    'x_int64': np.array([-2**53, 2**53], dtype=np.int64),
    'x_uint64': np.array([2**53, 0], dtype=np.uint64),
    'x_logical': np.array([True, False, True]),
    'x_complex': v * (1 + 1j),
    'x_matrix': np.arange(6.0).reshape(2, 3),
    'x_text': 'not a signal',
})

# MFPT-like: a struct `bearing` with the signal gs and its metadata (sr: sample rate in
# Hz, rate: shaft rate in Hz, load: lbs), as in the MFPT fault data sets.
gs = np.round(np.sin(2 * np.pi * 0.07 * np.arange(128)) + 0.1 * rng.standard_normal(128), 6)
savemat('mfpt_struct.mat', {'bearing': {'gs': gs.reshape(-1, 1), 'sr': 48828.0,
                                        'rate': 25.0, 'load': 270.0}})

# Compressed (miCOMPRESSED, MATLAB -v7): the same struct layout plus a top-level signal.
comp = np.round(rng.standard_normal(200), 6)
savemat('compressed.mat', {'sig': comp.reshape(-1, 1),
                           'bearing': {'gs': gs.reshape(-1, 1), 'sr': 97656.0, 'rate': 25.0}},
        do_compression=True)

# CWRU-like: drive-end and fan-end channels and the speed, named as in CWRU's originals.
de = np.round(rng.standard_normal(150) * 0.2, 6)
fe = np.round(rng.standard_normal(150) * 0.1, 6)
savemat('cwru_like.mat', {'X097_DE_time': de.reshape(-1, 1), 'X097_FE_time': fe.reshape(-1, 1),
                          'X097RPM': np.array([[1796.0]])})
# Two records' drive-end channels in one file (as some CWRU files hold): `DE` is ambiguous.
savemat('cwru_two_records.mat', {'X098_DE_time': de.reshape(-1, 1),
                                 'X099_DE_time': fe.reshape(-1, 1), 'X098RPM': 1772.0})

# MATLAB v4 (format='4'): a different, older container.
savemat('v4.mat', {'x': v.reshape(-1, 1)}, format='4')

# MATLAB v7.3: an HDF5 file behind a 512-byte header, as MATLAB's `save -v7.3` writes it.
with h5py.File('v73.mat', 'w', userblock_size=512) as f:
    f.create_dataset('x', data=v.reshape(1, -1))
header = b'MATLAB 7.3 MAT-file, Platform: GLNXA64, Created on: Mon Jan  1 00:00:00 2024 HDF5 schema 1.00 .'
with open('v73.mat', 'r+b') as f:
    f.write(header.ljust(116, b' ') + b'\x00' * 8 + b'\x00\x02' + b'IM')

# Truncated (the compressed file cut in half) and garbage (seeded random bytes).
data = open('compressed.mat', 'rb').read()
open('truncated.mat', 'wb').write(data[:len(data) // 2])
open('garbage.mat', 'wb').write(rng.integers(0, 256, 600, dtype=np.uint8).tobytes())

np.savez('mat_expected.npz', gs=gs, comp=comp, de=de, fe=fe)
