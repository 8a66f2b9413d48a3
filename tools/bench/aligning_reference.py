#!/usr/bin/python3
"""The public NOCS/OV9D pose fitting (`aligning.py`'s estimateSimilarityTransform), restated
for benchmarking ov9d against it on the same correspondences. Not a copy: the same algorithm
and parameters, written anew, including the behaviour the issue points out.

What it does, as the public code does:
  - pass threshold: the ratio of the mean norms of target and source (whichever is > 1),
    stop threshold: 1/100 of it; 100 iterations;
  - each iteration fits Umeyama on 5 random correspondences (with replacement) and scores the
    model by the norm of all residuals, keeping the lowest; an inlier is a residual below the
    pass threshold;
  - the model's rotation is built transposed (the public code's `np.matmul(U, Vh).T`, right for
    its row-vector translation but not for scoring), so the scores do not measure the fit and,
    with the threshold as large as the scale, every point ends up an "inlier": the final refit
    is a plain Umeyama on all points;
  - the final Umeyama on the chosen inliers gives scale, rotation, translation.

Usage: aligning_reference.py SRC.npy DST.npy RUNS  → prints one JSON line:
  {"median_s": …, "scale": …, "R": [9, row-major, dst_from_src], "t": [3], "inliers": n}
"""
import json
import sys
import time

import numpy as np


def umeyama(src, dst):
    """src, dst: 3×N. Returns scale, rotation as the public code builds it (transposed), t."""
    mu_s = src.mean(axis=1, keepdims=True)
    mu_d = dst.mean(axis=1, keepdims=True)
    cov = (dst - mu_d) @ (src - mu_s).T / src.shape[1]
    u, d, vh = np.linalg.svd(cov)
    if np.linalg.det(u) * np.linalg.det(vh) < 0:
        d[-1] = -d[-1]
        u[:, -1] = -u[:, -1]
    rotation_t = (u @ vh).T
    scale = d.sum() / np.var(src, axis=1).sum()
    t = mu_d[:, 0] - mu_s[:, 0].dot(scale * rotation_t)
    return scale, rotation_t, t


def transform(scale, rotation_t, t):
    m = np.identity(4)
    m[:3, :3] = scale * rotation_t  # as the public code: the transposed rotation, for scoring
    m[:3, 3] = t
    return m


def estimate(src, dst, rng):
    n = src.shape[0]
    src_h = np.vstack([src.T, np.ones((1, n))])
    dst_h = np.vstack([dst.T, np.ones((1, n))])
    norm_t = np.mean(np.linalg.norm(dst, axis=1))
    norm_s = np.mean(np.linalg.norm(src, axis=1))
    pass_t = max(norm_t / norm_s, norm_s / norm_t)
    stop_t = pass_t / 100
    best_residual, best_inliers = np.inf, np.arange(n)
    for _ in range(100):
        pick = rng.integers(n, size=5)
        m = transform(*umeyama(src_h[:3, pick], dst_h[:3, pick]))
        residuals = np.linalg.norm((dst_h - m @ src_h)[:3, :], axis=0)
        residual = np.linalg.norm(residuals)
        if residual < best_residual:
            best_residual = residual
            best_inliers = np.where(residuals < pass_t)[0]
        if best_residual < stop_t:
            break
    scale, rotation_t, t = umeyama(src_h[:3, best_inliers], dst_h[:3, best_inliers])
    # dst = scale · R · src + t with R = rotation_t.T (the row-vector convention undone).
    return scale, rotation_t.T, t, len(best_inliers)


def main():
    src = np.load(sys.argv[1]).astype(np.float64)
    dst = np.load(sys.argv[2]).astype(np.float64)
    runs = int(sys.argv[3])
    times = []
    for k in range(runs):
        rng = np.random.default_rng(k)
        start = time.perf_counter()
        scale, rotation, t, inliers = estimate(src, dst, rng)
        times.append(time.perf_counter() - start)
    print(json.dumps({"median_s": float(np.median(times)), "scale": float(scale),
                      "R": rotation.reshape(-1).tolist(), "t": t.tolist(), "inliers": inliers}))


if __name__ == "__main__":
    main()
