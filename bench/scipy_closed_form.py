"""Gaitwave's own closed-form work in NumPy/SciPy, timed on the benchmark's 16-signal animal.

Part of `cargo xtask bench` (BENCHMARKS.md), beside `scipy_pipeline.py` (the thesis pipeline,
which runs a 32768-point spline and FFT that `analyze` does not run); run as

    python3 bench/scipy_closed_form.py SIGNALS_CSV

The same computation as `analyze` (docs/method.md, sections 4 and 5), batched over the signals
as NumPy does best: read the text (`numpy.loadtxt`), take the stride of L = 30 frames from
frame s = 10 of every signal, subtract each one's mid-range bias, take one L-point FFT per
signal (`numpy.fft.fft` along the rows), multiply by the periodic cubic spline's kernel
`sinc^4(h / L) 3 / (2 + cos(2 pi h / L)) / L` for the stride harmonics h = 0 ..= K / R
(K = 250, R = 5), giving the model's amplitudes and phases; then the error of that series
against the spline on a one-stride grid of G = 4096 points (the spline sampled by
`scipy.interpolate.CubicSpline(bc_type="periodic")`, the series by `numpy.fft.irfft`), its RMS
and its maximum. Figures are printed as `RESULT <id> <median us> us <runs> <batch> <what>`.
"""

import io
import sys

import numpy as np
from scipy.interpolate import CubicSpline

from scipy_pipeline import measure

L, START, R, K, G = 30, 10, 5, 250, 4096


def read_signals(text):
    """The signal columns (every column but `frame`) of a signals CSV, one row per signal."""
    lines = [line for line in text.splitlines() if line and not line.startswith("#")]
    header = lines[0].split(",")
    data = np.loadtxt(io.StringIO("\n".join(lines[1:])), delimiter=",", ndmin=2)
    keep = [j for j, name in enumerate(header) if name not in ("frame", "time", "time_s")]
    return data[:, keep].T


# The closed form's kernel and the grid, which depend on the settings only (as in `analyze`,
# which plans its grid once per pipeline).
H = K // R
_h = np.arange(H + 1)
_x = _h / L
KERNEL = np.sinc(_x) ** 4 * 3.0 / (2.0 + np.cos(2.0 * np.pi * _x)) / L
GRID = np.arange(G) * (L / G)
KNOTS = np.arange(L + 1)


def analyze(text):
    """Amplitudes and phases of bins 0..K (the stride harmonics at R h), RMS and max error."""
    signals = read_signals(text)
    strides = signals[:, START:START + L]
    bias = (strides.max(axis=1) + strides.min(axis=1)) / 2.0
    strides = strides - bias[:, None]
    dft = np.fft.fft(strides, axis=1)
    c = dft[:, _h % L] * KERNEL
    amplitude = np.abs(c) * 2.0
    amplitude[:, 0] /= 2.0
    phase = np.angle(c)
    # The spline over one stride, sampled on the grid, all signals at once.
    closed = np.concatenate([strides, strides[:, :1]], axis=1)
    spline = CubicSpline(KNOTS, closed, axis=1, bc_type="periodic")(GRID)
    spectrum = np.zeros((strides.shape[0], G // 2 + 1), dtype=complex)
    spectrum[:, :H + 1] = c * G
    series = np.fft.irfft(spectrum, G, axis=1)
    diff = series - spline
    rms = np.sqrt(np.mean(diff * diff, axis=1))
    return amplitude, phase, rms, np.abs(diff).max(axis=1)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: scipy_closed_form.py SIGNALS_CSV")
    with open(sys.argv[1], encoding="utf-8") as f:
        text = f.read()
    amplitude, _, rms, _ = analyze(text)
    assert amplitude.shape == (16, H + 1), amplitude.shape
    print(f"CHECK\tclosed_form.signal0.rmsError\t{rms[0]:.12e}\tsignal0.amplitude5\t{amplitude[0, 1]:.12e}")
    measure("scipy_closed.analyze",
            f"the closed form, batched: loadtxt, L-point FFT x kernel, {G}-point stride-grid error, 16 signals",
            101, 1, lambda: analyze(text), warm_s=1.0)


if __name__ == "__main__":
    main()
