#!/usr/bin/python3
"""Reference values for tests/eval/nocs_compat_test.cpp: NOCS_CVPR2019 utils.py's
compute_3d_iou_new, compute_RT_degree_cm_symmetry and compute_ap_from_matches_scores, restated
with numpy (the same formulas, written anew) and run on the fixed inputs below. Run it with
Debian's python3-numpy and paste its output into the test when the inputs change."""
import math

import numpy as np


def rot(axis, angle):
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k


def rt(r, t):
    m = np.eye(4)
    m[:3, :3] = r
    m[:3, 3] = t
    return m


def get_3d_bbox(s):
    b = np.array([[s[0] / 2, +s[1] / 2, s[2] / 2], [s[0] / 2, +s[1] / 2, -s[2] / 2],
                  [-s[0] / 2, +s[1] / 2, s[2] / 2], [-s[0] / 2, +s[1] / 2, -s[2] / 2],
                  [+s[0] / 2, -s[1] / 2, s[2] / 2], [+s[0] / 2, -s[1] / 2, -s[2] / 2],
                  [-s[0] / 2, -s[1] / 2, s[2] / 2], [-s[0] / 2, -s[1] / 2, -s[2] / 2]])
    return b.T


def transform(coords, m):
    h = np.vstack([coords, np.ones((1, coords.shape[1]))])
    out = m @ h
    return out[:3, :] / out[3, :]


def asym_iou(rt1, rt2, s1, s2):
    b1 = transform(get_3d_bbox(s1), rt1)
    b2 = transform(get_3d_bbox(s2), rt2)
    b1max, b1min = np.amax(b1, axis=0), np.amin(b1, axis=0)
    b2max, b2min = np.amax(b2, axis=0), np.amin(b2, axis=0)
    omin, omax = np.maximum(b1min, b2min), np.minimum(b1max, b2max)
    inter = 0 if np.amin(omax - omin) < 0 else np.prod(omax - omin)
    union = np.prod(b1max - b1min) + np.prod(b2max - b2min) - inter
    return inter / union


def iou_new(rt1, rt2, s1, s2, symmetric):
    if not symmetric:
        return asym_iou(rt1, rt2, s1, s2)
    best = 0
    for i in range(20):
        t = 2 * math.pi * i / 20
        ry = np.array([[math.cos(t), 0, math.sin(t), 0], [0, 1, 0, 0],
                       [-math.sin(t), 0, math.cos(t), 0], [0, 0, 0, 1]])
        best = max(best, asym_iou(rt1 @ ry, rt2, s1, s2))
    return best


def rt_error(rt1, rt2, kind):
    r1 = rt1[:3, :3] / np.cbrt(np.linalg.det(rt1[:3, :3]))
    r2 = rt2[:3, :3] / np.cbrt(np.linalg.det(rt2[:3, :3]))
    if kind == "continuous":
        y = np.array([0, 1, 0])
        y1, y2 = r1 @ y, r2 @ y
        theta = np.arccos(y1.dot(y2) / (np.linalg.norm(y1) * np.linalg.norm(y2)))
    elif kind == "discrete":
        flip = np.diag([-1.0, 1.0, -1.0])
        theta = min(np.arccos((np.trace(r1 @ r2.T) - 1) / 2),
                    np.arccos((np.trace(r1 @ flip @ r2.T) - 1) / 2))
    else:
        theta = np.arccos((np.trace(r1 @ r2.T) - 1) / 2)
    return theta * 180 / np.pi, np.linalg.norm(rt1[:3, 3] - rt2[:3, 3]) * 100


def voc_ap(pred_match, scores, n_gt):
    order = np.argsort(scores)[::-1]
    pm = np.asarray(pred_match)[order]
    precisions = np.cumsum(pm > -1) / (np.arange(len(pm)) + 1)
    recalls = np.cumsum(pm > -1).astype(np.float32) / n_gt
    precisions = np.concatenate([[0], precisions, [0]])
    recalls = np.concatenate([[0], recalls, [1]])
    for i in range(len(precisions) - 2, -1, -1):
        precisions[i] = np.maximum(precisions[i], precisions[i + 1])
    idx = np.where(recalls[:-1] != recalls[1:])[0] + 1
    return np.sum((recalls[idx] - recalls[idx - 1]) * precisions[idx])


# Metres, as NOCS: translations 0.5–0.8 m, sizes 0.1–0.3 m.
gt = rt(rot([0.2, 1, 0.1], 0.7), [0.05, -0.02, 0.70])
pred = rt(rot([0.25, 1, 0.0], 1.2), [0.07, -0.01, 0.72])
s_gt, s_pred = [0.12, 0.25, 0.12], [0.10, 0.22, 0.14]
print("iou_ns %.17g" % iou_new(pred, gt, s_pred, s_gt, False))
print("iou_cs %.17g" % iou_new(pred, gt, s_pred, s_gt, True))
for kind in ["none", "continuous", "discrete"]:
    d, c = rt_error(pred, gt, kind)
    print("rt_%s %.17g %.17g" % (kind, d, c))
print("ap %.17g" % voc_ap([0, -1, 2, -1, 1], [0.9, 0.8, 0.7, 0.95, 0.5], 4))
