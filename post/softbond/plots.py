"""Small plotting helpers shared by analyze-run and the study drivers.

Import from a script in the repository:

    from softbond import plots as spl
    figure, axes = spl.overlay(chi, ucs, ucs_sd, chi_paper, ucs_paper,
                               xlabel="chi (-)", ylabel="UCS (MPa)")
    spl.save(figure, "out/ucs_vs_chi", fmt="png", dpi=150)

Every function returns the matplotlib objects it made and never shows a
window (Agg backend). Colours follow the crack pictures: tensile blue,
shear green; our results black, the paper's red.
"""

from typing import Optional, Sequence, Tuple, Union

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.axes import Axes  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

TENSILE_COLOUR = "tab:blue"
SHEAR_COLOUR = "tab:green"
OURS_COLOUR = "black"
PAPER_COLOUR = "tab:red"
FORMATS = ("png", "pdf", "svg")

# Values to plot: a list of numbers or a numpy array; a colour: a name or an RGB(A) tuple.
ArrayLike = Union[Sequence[float], np.ndarray]
Colour = Union[str, Tuple[float, ...]]


def save(figure: Figure, path: str, fmt: str = "png", dpi: int = 150) -> str:
    """Write figure to path (its suffix replaced by .fmt); return the path."""
    if fmt not in FORMATS:
        raise ValueError(f"format {fmt!r}: accepted {', '.join(FORMATS)}")
    root = path.rsplit(".", 1)[0] if path.endswith(
        tuple("." + f for f in FORMATS)) else path
    out = f"{root}.{fmt}"
    figure.tight_layout()
    figure.savefig(out, dpi=dpi)
    plt.close(figure)
    return out


def overlay(xs_ours: ArrayLike, ys_ours: ArrayLike, err_ours: Optional[ArrayLike],
            xs_paper: Optional[ArrayLike], ys_paper: Optional[ArrayLike], xlabel: str = "",
            ylabel: str = "", title: str = "", label_ours: str = "this model",
            label_paper: str = "Ma & Huang", axes: Optional[Axes] = None,
            colour_ours: str = OURS_COLOUR, colour_paper: str = PAPER_COLOUR,
            paper_marker_size: Optional[float] = None,
            legend_fontsize: Optional[float] = None) -> Tuple[Figure, Axes]:
    """Our points (with error bars err_ours, or None) against the paper's.

    The paper's values are drawn as open squares joined by a dashed line
    (red unless colour_paper), ours as dots with error bars joined by a
    solid line (black unless colour_ours); an empty series is not drawn.
    Called again on the same axes it adds a series (the study reports'
    one colour per curve).  Returns (figure, axes).
    """
    figure, axes = _figure_and_axes(axes)
    if len(xs_ours):
        axes.errorbar(xs_ours, ys_ours, yerr=err_ours, fmt="o-",
                      color=colour_ours, capsize=3, label=label_ours)
    if xs_paper is not None and len(xs_paper):
        axes.plot(xs_paper, ys_paper, "s--", color=colour_paper,
                  markerfacecolor="none", label=label_paper,
                  **({"markersize": paper_marker_size} if paper_marker_size else {}))
    axes.set_xlabel(xlabel)
    axes.set_ylabel(ylabel)
    if title:
        axes.set_title(title)
    axes.grid(alpha=0.3)
    axes.legend(fontsize=legend_fontsize)
    return figure, axes


def _figure_and_axes(axes, polar=False):
    if axes is not None:
        return axes.figure, axes
    kwargs = {"subplot_kw": {"projection": "polar"}} if polar else {}
    return plt.subplots(figsize=(6, 4.5), **kwargs)


def rose_counts(angles_deg: ArrayLike, span_deg: float, bin_deg: float
                ) -> Tuple[np.ndarray, np.ndarray]:
    """(edges in degrees, counts) of angles in [0, span_deg] in equal bins;
    the last bin is closed, as in softbond_post.orientation_histogram."""
    edges = np.arange(0.0, span_deg + bin_deg / 2, bin_deg)
    return edges, np.histogram(angles_deg, bins=edges)[0]


def rose(axes: Axes, groups: Sequence[Tuple[ArrayLike, Colour, str]], span_deg: float = 90.0,
         bin_deg: float = 10.0, normalise: bool = False, mirror: bool = False,
         title: str = "") -> Axes:
    """Polar histogram (rose diagram) on polar axes.

    groups: list of (angles_deg, colour, label); each group's bars are
    drawn side by side inside each bin, bar length = count (or the group's
    fraction of its own total when normalise is True). span_deg is 90 for a
    dip (0 = horizontal, 90 = vertical) and 180 for an axial azimuth;
    mirror=True repeats the bars at +180 deg, as an axial quantity (a normal
    and its opposite) should be drawn. Returns the axes.
    """
    width = np.radians(bin_deg) / max(1, len(groups))
    for k, (angles, colour, label) in enumerate(groups):
        edges, counts = rose_counts(np.asarray(angles), span_deg, bin_deg)
        values = counts / max(1, counts.sum()) if normalise else counts
        starts = np.radians(edges[:-1]) + k * width
        for offset in ((0.0, np.pi) if mirror else (0.0,)):
            axes.bar(starts + offset, values, width=width, align="edge",
                     color=colour, edgecolor="white", linewidth=0.5,
                     label=label if offset == 0.0 else None)
    axes.set_thetamin(0)
    axes.set_thetamax(360 if mirror else span_deg)
    axes.set_rlabel_position(span_deg / 2 + 5 if not mirror else 67.5)
    if not normalise:
        axes.yaxis.set_major_locator(MaxNLocator(5, integer=True))
    if title:
        axes.set_title(title, pad=12)
    return axes
