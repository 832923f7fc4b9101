"""The experiments' figures (tracking, angles, tension ratios)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

# figures selects the file-only backend before pyplot is first imported.
from shoulder_runtime.experiments.figures import plt, save



def error_vs_time(series: dict[str, tuple[np.ndarray, np.ndarray]], path: Path, title: str) -> Path:
    """Tip-to-target distance (cm) against time, one line per label."""
    fig, ax = plt.subplots(figsize=(7, 3.5))
    for label, (times, errors) in series.items():
        ax.plot(times, 100 * errors, label=label)
    ax.set(xlabel="time [s]", ylabel="elbow tip error [cm]", title=title)
    ax.grid(alpha=0.3)
    ax.legend()
    return save(fig, path)


def elevation_vs_time(series: dict[str, tuple[np.ndarray, np.ndarray]], path: Path,
                      reference: dict[str, float]) -> Path:
    """Humeral elevation against time per movement, with the paper's range as dashed lines."""
    fig, ax = plt.subplots(figsize=(7, 3.5))
    for (label, (times, angles)), colour in zip(series.items(), plt.rcParams["axes.prop_cycle"].by_key()["color"]):
        ax.plot(times, angles, label=label, color=colour)
        if label in reference:
            ax.axhline(reference[label], color=colour, linestyle="--", linewidth=0.8)
    ax.set(xlabel="time [s]", ylabel="humeral elevation [deg]",
           title="Range of motion (dashed: paper / human)")
    ax.grid(alpha=0.3)
    ax.legend()
    return save(fig, path)


def bone_angles(panels: dict[str, tuple[np.ndarray, dict[str, np.ndarray]]], path: Path) -> Path:
    """Clavicle, scapula and humerus rotation against time, one panel per condition (shared axes)."""
    fig, axes = plt.subplots(len(panels), 1, figsize=(7, 2.8 * len(panels)), sharex=True, sharey=True)
    for ax, (label, (times, angles)) in zip(np.atleast_1d(axes), panels.items()):
        for bone, values in angles.items():
            ax.plot(times, values, label=bone)
        ax.set(ylabel="rotation from reference [deg]", title=label)
        ax.grid(alpha=0.3)
        ax.legend(loc="upper left")
    np.atleast_1d(axes)[-1].set_xlabel("time [s]")
    return save(fig, path)


def tension_heatmap(panels: dict[str, tuple[np.ndarray, np.ndarray, np.ndarray]], names: list[str],
                    path: Path) -> Path:
    """Mean tension/Fmax per muscle (rows, named) against time, one panel per condition, one shared scale.

    A side's muscles as overlaid lines cannot be told apart; a row per muscle can. The
    colour scale is white at 1 (tension = Fmax): blue below, red above, so
    a muscle pulling past its maximum force stands out. The spread over
    trials is in the per-muscle grid (tension_grid).
    """
    from matplotlib.colors import TwoSlopeNorm

    peak = max(float(np.nanmax(mean)) for _, mean, _ in panels.values())
    norm = TwoSlopeNorm(vmin=0.0, vcenter=1.0, vmax=max(1.5, peak))
    fig, axes = plt.subplots(1, len(panels), figsize=(5.2 * len(panels), 0.28 * len(names) + 1.6), sharey=True,
                             squeeze=False, layout="constrained")
    for ax, (label, (times, mean, _)) in zip(axes[0], panels.items()):
        image = ax.imshow(mean.T, aspect="auto", cmap="RdBu_r", norm=norm, interpolation="nearest",
                          extent=(times[0], times[-1], len(names) - 0.5, -0.5))
        ax.set(title=label, xlabel="time [s]")
    axes[0, 0].set_yticks(range(len(names)), names, fontsize=7)
    fig.colorbar(image, ax=axes[0].tolist(), label="mean tension / Fmax (white = 1)")
    return save(fig, path, tight=False)


def hide_unused(axes: np.ndarray, used: int) -> None:
    """Switch off the grid's panels past the first `used`; with shared x axes only the bottom row shows tick
    labels, so a panel above a switched-off one shows its own."""
    flat, columns = axes.ravel(), axes.shape[1]
    for k in range(used, len(flat)):
        flat[k].axis("off")
        if k >= columns:
            flat[k - columns].tick_params(labelbottom=True)


def tension_grid(panels: dict[str, tuple[np.ndarray, np.ndarray, np.ndarray]], names: list[str], path: Path) -> Path:
    """One small plot per muscle with every condition's mean line and +- std band, to compare them."""
    columns = 5
    rows = -(-len(names) // columns)
    fig, axes = plt.subplots(rows, columns, figsize=(2.6 * columns, 1.9 * rows), sharex=True, sharey=True)
    for k, (ax, name) in enumerate(zip(axes.ravel(), names)):
        for label, (times, mean, std) in panels.items():
            line, = ax.plot(times, mean[:, k], linewidth=1.0, label=label)
            ax.fill_between(times, mean[:, k] - std[:, k], mean[:, k] + std[:, k], color=line.get_color(),
                            alpha=0.25, linewidth=0)
        ax.axhline(1.0, color="black", linestyle="--", linewidth=0.6)
        ax.set_title(name, fontsize=7)
        ax.tick_params(labelsize=6)
        ax.grid(alpha=0.3)
    hide_unused(axes, len(names))
    axes.ravel()[0].legend(fontsize=6)
    fig.supxlabel("time [s]", fontsize=8)
    fig.supylabel("tension / Fmax", fontsize=8)
    return save(fig, path)


def images_side_by_side(images: dict[str, np.ndarray], path: Path) -> Path:
    """Rendered images in one row, each titled."""
    fig, axes = plt.subplots(1, len(images), figsize=(4.2 * len(images), 3.4))
    for ax, (label, image) in zip(np.atleast_1d(axes), images.items()):
        ax.imshow(image)
        ax.set_title(label)
        ax.axis("off")
    return save(fig, path)


RHYTHM_LABELS = {
    "gh_elevation": "GH elevation", "st_upward_rotation": "scapular upward rotation",
    "st_posterior_tilt": "scapular posterior tilt", "st_protraction": "scapular internal rotation (protraction)",
    "sc_elevation": "clavicle elevation", "sc_protraction": "clavicle protraction (negative: retraction)",
    "gh_xzy_axial_rotation": "GH axial rotation, X-Z'-Y'' (+ internal)",
}


def rhythm_curves(grid: np.ndarray, conditions: dict[str, dict[str, tuple[np.ndarray, np.ndarray]]],
                  reference_grid: np.ndarray, reference: dict[str, np.ndarray], path: Path, title: str) -> Path:
    """One panel per angle against humerothoracic elevation: each condition's mean line and +- sd band,
    the in-vivo mean dashed."""
    names = list(RHYTHM_LABELS)
    fig, axes = plt.subplots(2, 4, figsize=(16, 6.5), sharex=True)
    hide_unused(axes, len(names))
    for ax, name in zip(axes.ravel(), names):
        for label, curves in conditions.items():
            mean, sd = curves[name]
            line, = ax.plot(grid, mean, label=f"{label} ligaments")
            ax.fill_between(grid, mean - sd, mean + sd, color=line.get_color(), alpha=0.2, linewidth=0)
        if name in reference:
            ax.plot(reference_grid, reference[name], color="black", linestyle="--", label="in vivo (Ludewig 2009)")
        ax.set_title(RHYTHM_LABELS[name], fontsize=9)
        ax.set_ylabel("[deg]")
        ax.grid(alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("humerothoracic elevation [deg]")
    axes[0, 0].legend(fontsize=7)
    fig.suptitle(title)
    return save(fig, path)
