"""Regenerates the I/O test fixtures with NumPy/SciPy (the independent reference for
tests/io.rs). Run from this folder: python3 make_fixtures.py"""
import numpy as np
from scipy.io import wavfile

v = np.array([0.5, -1.25, 3.0, 1e-3])
np.save('f32_col.npy', v.astype(np.float32).reshape(-1, 1))
np.save('i16_row.npy', np.array([[-32768, -1, 0, 1000, 32767]], dtype=np.int16))
np.save('f8_big.npy', v.astype('>f8'))
np.save('u8.npy', np.array([0, 255, 7], dtype=np.uint8))
np.save('c16.npy', v.astype(np.complex128))
np.save('f8_3d.npy', np.zeros((2, 2, 2)))
np.save('f8_2col_fortran.npy', np.asfortranarray(np.array([[1., 10.], [2., 20.], [3., 30.]])))
np.save('i32_2col.npy', np.array([[1, -2], [3, -4], [5, -6]], dtype=np.int32))
np.save('empty.npy', np.zeros(0))
np.savez('two_keys.npz', DE=v.reshape(-1, 1), FE=(2 * v).reshape(-1, 1))
np.savez_compressed('compressed.npz', DE=v)
wavfile.write('i16_stereo.wav', 8000,
              np.array([[0, 100], [-32768, 32767], [16384, -16384]], dtype=np.int16))
wavfile.write('f32_mono.wav', 44100, v.astype(np.float32))
wavfile.write('i32_mono.wav', 12000, np.array([2**30, -2**31, 5], dtype=np.int32))
open('bad.csv', 'w').write('time_s,accel\n0.0,1.0\n0.1,abc\n')
# an .npz with a float array and a JSON text (a 0-d '<U' array), as `simulate --out x.npz` writes
np.savez('text_meta.npz', t=np.array([0.0, 0.5, 1.0]),
         meta=np.array('{"crate": "bearing-vibration", "faults": ["outer", "ball"], "note": "\u00fcn\u00efcode \u2713"}'))
