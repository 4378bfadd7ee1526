"""The 0.25 m navigation grid of a room: free cells, connectivity and reach.

ALFRED's agent lives on a 0.25 m grid with four headings. The generator uses this module to
reject layouts where some receptacle or object cannot be reached, and the loader uses it to
pick start poses; the expert planner (later) plans on the same grid.
"""

from __future__ import annotations

import collections

import numpy as np

from lacma_mjx.scenes import topology as topo

REACH = 1.5  # ALFRED's visibility / interaction distance
# Reach the generator demands: furniture within REACH - 0.1 of a free cell's camera (slack for
# opening and closing), objects within OBJECT_REACH (slack for the written 1e-4 rounding only,
# so that objects may start in low drawers and cabinets).
OBJECT_REACH = REACH - 0.02


def grid_axes(width: float, depth: float) -> tuple[np.ndarray, np.ndarray]:
    """Grid point coordinates: multiples of 0.25 m strictly inside the walls."""
    nx = int(round(width / topo.GRID))
    ny = int(round(depth / topo.GRID))
    return topo.GRID * np.arange(1, nx), topo.GRID * np.arange(1, ny)


def rect_distance(px: np.ndarray, py: np.ndarray, rect: tuple[float, float, float, float]):
    """Distance from points to an axis-aligned rectangle (x0, y0, x1, y1); 0 inside."""
    x0, y0, x1, y1 = rect
    dx = np.maximum(np.maximum(x0 - px, 0.0), px - x1)
    dy = np.maximum(np.maximum(y0 - py, 0.0), py - y1)
    return np.hypot(dx, dy)


def free_cells(
    width: float, depth: float, rects: list[tuple[float, float, float, float]]
) -> np.ndarray:
    """Boolean (nx-1, ny-1) grid: True where the agent fits with its contact clearance."""
    xs, ys = grid_axes(width, depth)
    px, py = np.meshgrid(xs, ys, indexing="ij")
    clear = topo.AGENT_CLEARANCE + 0.005
    eps = 1e-5  # so that float noise in a footprint (read back from a file) flips no cell
    free = ((px >= clear - eps) & (px <= width - clear + eps) & (py >= clear - eps)
            & (py <= depth - clear + eps))
    for r in rects:
        free &= rect_distance(px, py, r) >= clear - eps
    return free


def largest_component(free: np.ndarray) -> np.ndarray:
    """Mask of the largest 4-connected component of free cells."""
    seen = np.zeros_like(free, dtype=np.int32)
    best, best_size, label = None, 0, 0
    for start in zip(*np.nonzero(free)):
        if seen[start]:
            continue
        label += 1
        queue = collections.deque([start])
        seen[start] = label
        size = 0
        while queue:
            i, j = queue.popleft()
            size += 1
            for di, dj in ((1, 0), (-1, 0), (0, 1), (0, -1)):
                a, b = i + di, j + dj
                if 0 <= a < free.shape[0] and 0 <= b < free.shape[1] and free[a, b] and not seen[a, b]:
                    seen[a, b] = label
                    queue.append((a, b))
        if size > best_size:
            best, best_size = label, size
    if best is None:
        return np.zeros_like(free)
    return seen == best


def aabb_distance(point: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Euclidean distance from point(s) (..., 3) to the box [lo, hi]."""
    d = np.maximum(np.maximum(lo - point, 0.0), point - hi)
    return np.linalg.norm(d, axis=-1)


def component_cameras(component: np.ndarray, width: float, depth: float) -> np.ndarray:
    """(K, 3) camera positions of the cells of ``component``."""
    xs, ys = grid_axes(width, depth)
    ij = np.argwhere(component)
    return np.stack([xs[ij[:, 0]], ys[ij[:, 1]], np.full(len(ij), topo.CAMERA_HEIGHT)], -1)


def reachable_cameras(cams: np.ndarray, lo: np.ndarray, hi: np.ndarray,
                      reach: float = REACH - 0.1) -> bool:
    """Whether some camera of ``cams`` (K, 3) is within ``reach`` of the box [lo, hi]."""
    return bool(np.any(aabb_distance(cams, np.asarray(lo), np.asarray(hi)) <= reach))


def reachable_from(
    component: np.ndarray, width: float, depth: float, lo: np.ndarray, hi: np.ndarray,
    reach: float = REACH - 0.1,
) -> bool:
    """Whether some cell of ``component`` has its camera within ``reach`` of the box."""
    return reachable_cameras(component_cameras(component, width, depth), lo, hi, reach)
