"""The thesis pipeline in NumPy/SciPy, timed on the benchmark's 16-signal animal.

Part of `cargo xtask bench` (BENCHMARKS.md); run as

    python3 bench/scipy_pipeline.py SIGNALS_CSV

For every signal of the signals CSV (written, seeded, by the xtask): take the stride of
L = 30 frames from frame s = 10, subtract the mid-range bias, repeat it R = 5 times, fit a
periodic `scipy.interpolate.CubicSpline` through the M = R L samples (plus the first again at
t = M), evaluate it at N = 32768 points i M / N (endpoint excluded), `numpy.fft.rfft`, keep the
amplitudes and phases of bins 0..K (K = 250), rebuild the K-term series on the N grid by
`numpy.fft.irfft` of the truncated spectrum, and take its RMS and max error. Reading the text
is part of the timed work, as it is for `analyze`. Figures are printed as
`RESULT <id> <median us> us <runs> <batch> <what>`.
"""

import io
import sys
import time

import numpy as np
import scipy
from scipy.interpolate import CubicSpline

FPS, L, START, R, N, K = 24.0, 30, 10, 5, 32768, 250


def read_signals(text):
    """The signal columns (every column but `frame`) of a signals CSV."""
    lines = [line for line in text.splitlines() if line and not line.startswith("#")]
    header = lines[0].split(",")
    data = np.loadtxt(io.StringIO("\n".join(lines[1:])), delimiter=",", ndmin=2)
    keep = [j for j, name in enumerate(header) if name not in ("frame", "time", "time_s")]
    return [header[j] for j in keep], data[:, keep].T


def analyze_signal(values):
    """One signal through conditioning, upsampling, spectrum and reconstruction."""
    stride = values[START:START + L]
    bias = (stride.max() + stride.min()) / 2.0
    extended = np.tile(stride - bias, R)
    m = extended.size
    spline = CubicSpline(np.arange(m + 1), np.append(extended, extended[0]), bc_type="periodic")
    upsampled = spline(np.arange(N) * (m / N))
    spectrum = np.fft.rfft(upsampled)
    amplitude = np.abs(spectrum[:K + 1]) * (2.0 / N)
    amplitude[0] /= 2.0
    phase = np.angle(spectrum[:K + 1])
    truncated = np.zeros_like(spectrum)
    truncated[:K + 1] = spectrum[:K + 1]
    reconstructed = np.fft.irfft(truncated, N)
    diff = reconstructed - upsampled
    return amplitude, phase, np.sqrt(np.mean(diff * diff)), np.abs(diff).max()


def analyze(text):
    _, signals = read_signals(text)
    return [analyze_signal(v) for v in signals]


def measure(ident, what, runs, batch, f, warm_s=0.0):
    """Prints and returns the median over `runs` timings of `batch` calls of `f`, in us per
    call, after at least max(3, 2 batch) calls and `warm_s` seconds of warm-up."""
    end = time.perf_counter() + warm_s
    for _ in range(max(3, 2 * batch)):
        f()
    while time.perf_counter() < end:
        f()
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        for _ in range(batch):
            f()
        times.append((time.perf_counter() - t0) * 1e6 / batch)
    med = float(np.median(times))
    print(f"RESULT\t{ident}\t{med:.3f}\tus\t{runs}\t{batch}\t{what}", flush=True)
    return med


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: scipy_pipeline.py SIGNALS_CSV")
    with open(sys.argv[1], encoding="utf-8") as f:
        text = f.read()
    names, signals = read_signals(text)
    assert len(names) == 16, f"expected 16 signals, got {len(names)}"
    results = analyze(text)
    amp0, _, rms0, _ = results[0]
    print(f"CHECK\tsignal0.rmsError\t{rms0:.12e}\tsignal0.amplitude5\t{amp0[5]:.12e}")
    print(f"INFO\tscipy\tnumpy={np.__version__}\tscipy={scipy.__version__}\tpython={sys.version.split()[0]}")
    measure("scipy.analyze", "the thesis pipeline, 16 signals (read, spline, rfft, irfft, errors)", 21, 1,
            lambda: analyze(text))
    # Stages of one signal, for the share of each.
    stride = signals[0][START:START + L]
    extended = np.tile(stride - (stride.max() + stride.min()) / 2.0, R)
    grid = np.arange(N) * (extended.size / N)
    knots = np.arange(extended.size + 1)
    closed = np.append(extended, extended[0])
    measure("scipy.stage.spline", "CubicSpline(periodic) fit + 32768 samples, one signal", 51, 5,
            lambda: CubicSpline(knots, closed, bc_type="periodic")(grid))
    upsampled = CubicSpline(knots, closed, bc_type="periodic")(grid)
    measure("numpy.fft", "numpy.fft.rfft, 32768 points", 101, 20, lambda: np.fft.rfft(upsampled))
    spectrum = np.fft.rfft(upsampled)
    truncated = np.zeros_like(spectrum)
    truncated[:K + 1] = spectrum[:K + 1]
    measure("numpy.irfft", "numpy.fft.irfft of the truncated spectrum, 32768 points", 101, 20,
            lambda: np.fft.irfft(truncated, N))


if __name__ == "__main__":
    main()
