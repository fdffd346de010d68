"""The Python row of `warpbench bench chi2`: a numpy cosine-hemisphere
sampler through warpbench.chi2, 1M samples, best of --repeats by wall time.

Prints one JSON object: name, wall, cpu (CPU seconds of all threads: the
figure that does not depend on the machine's load), sampling, integration
(engine seconds), pdf_evaluations, p_value. Run by the bench with the
interpreter and build tree the module was built for.
"""
import argparse
import json
import time

import numpy as np

import warpbench


def cosine_hemisphere(u):
    """Malley's method on the uniform disk: pdf cos(theta) / pi."""
    r, phi = np.sqrt(u[:, 0]), 2 * np.pi * u[:, 1]
    x, y = r * np.cos(phi), r * np.sin(phi)
    return np.stack([x, y, np.sqrt(np.maximum(0, 1 - x * x - y * y))], axis=1)


def cosine_pdf(d):
    return np.maximum(d[:, 2], 0) / np.pi


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--samples", type=int, default=1_000_000)
    args = parser.parse_args()
    best = None
    for seed in range(args.repeats):
        wall0, cpu0 = time.perf_counter(), time.process_time()
        r = warpbench.chi2(cosine_hemisphere, cosine_pdf, "sphere", samples=args.samples, seed=seed)
        wall, cpu = time.perf_counter() - wall0, time.process_time() - cpu0
        if best is None or wall < best["wall"]:
            best = {"name": "python: numpy cosine_hemisphere (warpbench.chi2)", "wall": wall, "cpu": cpu,
                    "sampling": r.sampling_seconds, "integration": r.integration_seconds,
                    "pdf_evaluations": r.pdf_evaluations, "p_value": r.p_value}
    print(json.dumps(best))


if __name__ == "__main__":
    main()
