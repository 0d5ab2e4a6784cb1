#!/usr/bin/env python3
"""A spec's points and their periodogram, with matplotlib (docs/PYTHON.md).

    python3 examples/python/plot_points.py examples/specs/fig1.nile --subspace a --out a.png

Left: the subspace's samples in each pixel of a 4 x 4 image, one colour per pixel. Right: the
periodogram of one pixel's samples, |sum_j exp(-2 pi i k.x_j)|^2 / N over integer frequencies k,
the picture by which blue noise is judged: low power near the centre means no clumps.
"""
import argparse

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt
import numpy as np

import nile


def periodogram(points, frequencies):
    """|sum_j exp(-2 pi i k.x_j)|^2 / N for k in [-frequencies, frequencies]^2 (x along axis 1)."""
    k = np.arange(-frequencies, frequencies + 1)
    ex = np.exp(-2j * np.pi * np.outer(k, points[:, 0]))
    ey = np.exp(-2j * np.pi * np.outer(k, points[:, 1]))
    return np.abs(ey @ ex.T) ** 2 / len(points)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("spec", help="a .nile spec file")
    parser.add_argument("--subspace", help="a 2D or 3D subspace (3D: its x, y); the first 2D one if not given")
    parser.add_argument("--spp", type=int, help="samples per pixel for the periodogram (the spec's if not given)")
    parser.add_argument("--out", default="points.png", help="the picture (any matplotlib format)")
    args = parser.parse_args()

    sampler = nile.load(args.spec)
    name = args.subspace
    if name is None:
        name = next(n for n in sampler.subspaces if sampler.samples(n, 1, 1).shape[-1] >= 2)
    points = sampler.samples(name, 4, 4)  # (4, 4, spp, dims)
    one_pixel = sampler.samples(name, 1, 1, spp=args.spp)[0, 0, :, :2].astype(np.float64)

    figure, (left, right) = plt.subplots(1, 2, figsize=(10, 5))
    for y in range(points.shape[0]):
        for x in range(points.shape[1]):
            left.scatter(points[y, x, :, 0], points[y, x, :, 1], s=6)
    left.set_title(f"{sampler.name}: {name}, 4 x 4 pixels at {points.shape[2]} spp")
    left.set_aspect("equal")
    power = periodogram(one_pixel, 32)
    power[32, 32] = 0  # k = 0 is N, the point count: it would set the colour scale alone
    right.imshow(power, extent=(-32.5, 32.5, -32.5, 32.5), origin="lower", cmap="magma")
    right.set_title(f"periodogram of pixel (0, 0), {len(one_pixel)} samples")
    figure.savefig(args.out, dpi=80)
    print(f"{args.out}: {name} of {args.spec}")


if __name__ == "__main__":
    main()
