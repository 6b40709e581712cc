"""The paper's figures, sized for a two-column paper (single column 3.5 in, double 7.2 in).

Every function takes plain data (lists of numbers, image arrays) and returns a matplotlib
Figure; tools/figures decides what to draw and saves it. Fonts are 7-8 pt.
"""

import matplotlib

matplotlib.use("Agg")  # headless: no display needed

import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker as mticker  # noqa: E402
import matplotlib.transforms as mtransforms  # noqa: E402
import numpy as np  # noqa: E402

from . import stats  # noqa: E402

SINGLE_COLUMN = 3.5  # in
DOUBLE_COLUMN = 7.2  # in
PANEL_HEIGHT = 2.3  # in
STYLE = {
    "font.size": 8, "axes.titlesize": 8, "axes.labelsize": 8, "xtick.labelsize": 7,
    "ytick.labelsize": 7, "legend.fontsize": 7, "figure.titlesize": 8, "axes.linewidth": 0.6,
    "xtick.major.width": 0.6, "ytick.major.width": 0.6, "lines.linewidth": 0.8,
    "pdf.fonttype": 42, "ps.fonttype": 42,  # TrueType in the PDF: editable text, no Type 3
    "svg.hashsalt": "mrtasim", "image.interpolation": "nearest",  # matplotlib's, not a plug-in name
}
BASELINE_COLOR = "#bdbdbd"
OTHER_COLORS = ("#e6550d", "#31a354", "#756bb1", "#636363", "#d6616b", "#8c6d31")  # methods without a depth
DEPTH_COLORS = ("#c6dbef", "#6baed6", "#2171b5", "#08306b")
STAGES = (("tree_ms", "Tree generation (per agent)"), ("refine_ms", "Cost estimation (per agent)"),
          ("solve_ms", "Winner determination"))


def apply_style():
    """Resets matplotlib to its defaults plus STYLE, so no local matplotlibrc changes output."""
    matplotlib.rcdefaults()
    matplotlib.rcParams.update(STYLE)


def variant_label(variant):
    """Tick label of a variant: "baseline", "$D_T$ = 3", or another method's own label."""
    if variant == "baseline":
        return "baseline"
    if variant.startswith("D_T="):
        return "$D_T$ = " + variant.split("=", 1)[1]
    return variant


def _colors(variants):
    depths = [v for v in variants if v.startswith("D_T=")]
    others = [v for v in variants if v != "baseline" and not v.startswith("D_T=")]
    palette = DEPTH_COLORS[-len(depths):] if 0 < len(depths) <= len(DEPTH_COLORS) else DEPTH_COLORS
    by_variant = {v: palette[i % len(palette)] for i, v in enumerate(depths)}
    by_variant.update({v: OTHER_COLORS[i % len(OTHER_COLORS)] for i, v in enumerate(others)})
    return [BASELINE_COLOR if v == "baseline" else by_variant[v] for v in variants]


def _boxes(ax, series, showfliers, colors=None):
    """Box plot of [(variant, values)]: box = quartiles, line = median, diamond = mean,
    whiskers = 1.5 IQR. Colours: the paper's variants' unless given."""
    variants = [v for v, _ in series]
    bp = ax.boxplot([np.asarray(vals, dtype=float) for _, vals in series], widths=0.6, patch_artist=True,
                    showmeans=True, showfliers=showfliers,
                    medianprops={"color": "black", "linewidth": 1.0},
                    meanprops={"marker": "D", "markersize": 3, "markerfacecolor": "white",
                               "markeredgecolor": "black", "markeredgewidth": 0.6},
                    flierprops={"marker": "o", "markersize": 2, "markeredgewidth": 0.4, "alpha": 0.7},
                    boxprops={"linewidth": 0.6}, whiskerprops={"linewidth": 0.6}, capprops={"linewidth": 0.6})
    for patch, color in zip(bp["boxes"], colors or _colors(variants)):
        patch.set_facecolor(color)
    ax.set_xticks(range(1, len(variants) + 1), [variant_label(v) if colors is None else v.replace(", ", "\n")
                                                for v in variants])
    ax.tick_params(axis="x", length=0)
    ax.grid(axis="y", linewidth=0.3, color="#dddddd")
    ax.set_axisbelow(True)


def _annotate_improvement(ax, series, lower_is_better, reference="baseline"):
    """Writes each variant's mean improvement over the reference (the baseline) above its box."""
    base = dict(series).get(reference)
    if base is None or len(base) == 0:
        return
    low, high = ax.get_ylim()
    ax.set_ylim(low, high + 0.14 * (high - low))  # headroom for the labels
    where = mtransforms.blended_transform_factory(ax.transData, ax.transAxes)
    for i, (variant, vals) in enumerate(series, start=1):
        if variant == reference or len(vals) == 0:
            continue
        pct = stats.improvement(float(np.mean(base)), float(np.mean(vals)), lower_is_better)
        ax.text(i, 0.97, f"{pct:+.1f}%", transform=where, ha="center", va="top", fontsize=7)


def metric_figure(panels, ylabel, lower_is_better):
    """One box-plot panel per map: panels = [(map title, [(variant, values)])]; above each
    selective box, its mean improvement over the baseline in percent (positive = better)."""
    width = DOUBLE_COLUMN if len(panels) > 1 else SINGLE_COLUMN
    fig, axes = plt.subplots(1, len(panels), figsize=(width, PANEL_HEIGHT), layout="constrained", squeeze=False)
    for ax, (title, series) in zip(axes[0], panels):
        _boxes(ax, series, showfliers=True)
        ax.yaxis.set_major_locator(mticker.MaxNLocator(integer=True))  # steps and tasks are counts
        _annotate_improvement(ax, series, lower_is_better)
        ax.set_title(title)
    axes[0][0].set_ylabel(ylabel)
    return fig


def outcome_figure(panels):
    """Box plots of any study, one panel per group, three panels a row: panels = [(title, y label,
    lower_is_better, [(label, values)])], the reference first and grey; above every other box,
    its mean improvement over the reference in percent (positive = better)."""
    cols = min(3, len(panels))
    rows = (len(panels) + cols - 1) // cols
    width = DOUBLE_COLUMN if cols > 1 else SINGLE_COLUMN
    fig, axes = plt.subplots(rows, cols, figsize=(width, PANEL_HEIGHT * rows), layout="constrained", squeeze=False)
    for ax, (title, ylabel, lower_is_better, series) in zip(axes.flat, panels):
        colors = [BASELINE_COLOR] + [OTHER_COLORS[i % len(OTHER_COLORS)] for i in range(len(series) - 1)]
        _boxes(ax, series, showfliers=True, colors=colors)
        _annotate_improvement(ax, series, lower_is_better, reference=series[0][0])
        ax.set_title(title)
        ax.set_ylabel(ylabel)
    for ax in list(axes.flat)[len(panels):]:
        ax.set_visible(False)
    return fig


def _use_log_scale(series):
    """Log scale when every value is positive and they span more than a factor of 30."""
    values = np.concatenate([np.asarray(v, dtype=float) for _, v in series])
    return values.size > 0 and values.min() > 0 and values.max() / values.min() > 30


def computation_figure(title, by_stage):
    """Three panels (tree generation, cost estimation, winner determination) of box plots per
    variant: by_stage = {column: [(variant, values)]}; outliers are not drawn (too many)."""
    fig, axes = plt.subplots(1, len(STAGES), figsize=(DOUBLE_COLUMN, PANEL_HEIGHT), layout="constrained")
    for ax, (column, stage_title) in zip(axes, STAGES):
        series = by_stage[column]
        _boxes(ax, series, showfliers=False)
        if _use_log_scale(series):
            ax.set_yscale("log")
        ax.set_title(stage_title)
    axes[0].set_ylabel("ms per round")
    fig.suptitle(title)
    return fig


def image_strip(images, width, captions_below, text_lines=1):
    """Images side by side, widths in proportion to their pixel widths; images = [(text, array)].
    The text is a title above, or a caption below when captions_below; the height fits the
    images (less the layout's padding) plus `text_lines` lines of text, so no band is left empty."""
    pixel_widths = [img.shape[1] for _, img in images]
    tallest = max(img.shape[0] for _, img in images)
    image_width = width - 0.07 * (len(images) + 1)  # constrained layout pads around each panel
    height = image_width * tallest / sum(pixel_widths) + 0.05 + 0.17 * text_lines
    fig, axes = plt.subplots(1, len(images), figsize=(width, height), layout="constrained", squeeze=False,
                             gridspec_kw={"width_ratios": pixel_widths})
    for ax, (text, img) in zip(axes[0], images):
        gray = img.ndim == 2
        ax.imshow(img, cmap="gray" if gray else None, vmin=0 if gray else None, vmax=1 if gray else None)
        ax.set_xticks([])
        ax.set_yticks([])
        if captions_below:
            ax.set_xlabel(text)
        else:
            ax.set_title(text)
    return fig


def maps_figure(maps):
    """The maps side by side in one column: maps = [(title, image array)]; size below each."""
    fig = image_strip(maps, SINGLE_COLUMN, captions_below=False, text_lines=2)
    for ax, (_, img) in zip(fig.axes, maps):
        ax.set_xlabel(f"{img.shape[1]} x {img.shape[0]} px", fontsize=7)
    return fig


def snapshot_figure(snapshots):
    """The scenario-3 strip across both columns: snapshots = [(step, image array)]."""
    return image_strip([(f"t = {step}", img) for step, img in snapshots], DOUBLE_COLUMN, captions_below=True)
